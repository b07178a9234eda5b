// data/fit.json -> fit::CorrelationSettings of one flow family (doc/DESIGN.md Sec. 6): each
// fit's I range, standard-error filter, initial guess and bounds; errors name the key.
#pragma once
#include <nlohmann/json.hpp>

#include "fit/correlations.hpp"

namespace io {

fit::CorrelationSettings fitSettingsFromJson(const nlohmann::json& root, fit::FlowFamily family);

}  // namespace io
