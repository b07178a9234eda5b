// One rheology file -> the fit stage's fit::CaseData: its control (D_o or theta), the
// region-of-interest points with their standard errors, and the x-averaged v_x(y).
#pragma once
#include <string>

#include "fit/correlations.hpp"

namespace io {

fit::CaseData readFitCase(const std::string& rheology_h5, fit::FlowFamily family);

}  // namespace io
