// The fit stage's results as JSON and text: each fit with its parameters, se (and
// how it was chosen), covariance, filter counts and goodness of fit; the derived
// ranges; gnuplot tables of points, curves and residuals (one index per case).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fit/correlations.hpp"

namespace io {

nlohmann::json finiteOrNull(double x);
nlohmann::json goodnessToJson(const fit::FitOutcome& f);  // null when not assessed
nlohmann::json fitToJson(const fit::FitOutcome& f);
nlohmann::json rangeToJson(const fit::RangeSummary& r);
// header, then rows; two blank lines whenever the last column (the case) changes.
std::string formatTable(const std::string& header, const std::vector<std::vector<double>>& rows);
std::vector<std::vector<double>> curveRows(const std::vector<fit::CurvePoint>& curve);

}  // namespace io
