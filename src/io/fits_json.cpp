#include "io/fits_json.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace io {

using nlohmann::json;

json finiteOrNull(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

std::string formatTable(const std::string& header, const std::vector<std::vector<double>>& rows) {
  std::ostringstream text;
  text << std::setprecision(10) << header << "\n";
  double last_case = std::numeric_limits<double>::quiet_NaN();
  for (const std::vector<double>& row : rows) {
    if (!std::isnan(last_case) && row.back() != last_case) text << "\n\n";  // gnuplot index per case
    last_case = row.back();
    for (std::size_t k = 0; k < row.size(); ++k) text << (k ? " " : "") << row[k];
    text << "\n";
  }
  return text.str();
}

// chi2/dof against its limit, the runs test and the residuals by case (doc/DESIGN.md Sec. 6).
json goodnessToJson(const fit::FitOutcome& f) {
  if (!f.goodness) return nullptr;
  const fit::GoodnessOfFit& g = *f.goodness;
  json cases = json::array();
  for (const fit::CaseResiduals& c : g.by_case) {
    double control = std::nan("");
    for (std::size_t k = 0; k < f.points_used.size(); ++k)
      if (f.points_used[k].group == c.group) control = f.points_control[k];
    cases.push_back({{"case", finiteOrNull(control)}, {"n", c.n}, {"mean_z", c.mean_z}, {"rms_z", c.rms_z}});
  }
  return {{"verdict", g.verdict},
          {"good", g.good()},
          {"reduced_chi2", g.reduced_chi2},
          {"reduced_chi2_limit", g.reduced_chi2_limit},
          {"runs", g.runs},
          {"runs_z", g.runs_z},
          {"positive", g.positive},
          {"negative", g.negative},
          {"by_case", cases},
          {"rule", "good when chi2/dof <= 1 + 3 sqrt(2/dof) and the runs test z >= -3 (residual signs ordered by x)"}};
}

json fitToJson(const fit::FitOutcome& f) {
  const fit::FitResult& r = f.result;
  const bool has_parameters = r.status != fit::FitStatus::kFailed;
  const bool has_covariance = fit::hasCovariance(r.status);
  json params = json::object();
  if (has_parameters) {
    for (std::size_t k = 0; k < r.parameters.size(); ++k) {
      const fit::BoundState bound = k < r.bound_state.size() ? r.bound_state[k] : fit::BoundState::kFree;
      const double jackknife = k < f.case_jackknife_se.size() ? f.case_jackknife_se[k] : std::nan("");
      params[r.parameter_names[k]] = {
          {"value", r.parameters[k]},
          {"se", has_covariance ? finiteOrNull(f.reportedError(k)) : json(nullptr)},
          {"se_within", has_covariance ? finiteOrNull(r.standard_errors[k]) : json(nullptr)},
          {"se_case_jackknife", finiteOrNull(jackknife)},
          {"se_unscaled", has_covariance ? finiteOrNull(r.standard_errors_unscaled[k]) : json(nullptr)},
          {"at_bound", bound == fit::BoundState::kAtLower   ? json("lower")
                       : bound == fit::BoundState::kAtUpper ? json("upper")
                                                            : json(nullptr)}};
    }
  }
  json covariance = json(nullptr);
  if (has_covariance) {
    covariance = json::array();
    for (int i = 0; i < r.covariance.rows(); ++i) {
      json row = json::array();
      for (int j = 0; j < r.covariance.cols(); ++j) row.push_back(r.covariance(i, j));
      covariance.push_back(row);
    }
  }
  json fixed = json::object(), fixed_source = json::object();
  for (std::size_t k = 0; k < f.fixed_parameter_names.size(); ++k) {
    fixed[f.fixed_parameter_names[k]] = f.fixed_parameter_values[k];
    if (k < f.fixed_parameter_sources.size()) {
      fixed_source[f.fixed_parameter_names[k]] = f.fixed_parameter_sources[k];
    }
  }
  json solver = json(nullptr);
  if (r.solver_ran) {
    solver = {{"termination", r.solver.termination}, {"usable", r.solver.usable},
              {"iterations", r.solver.iterations},   {"initial_cost", r.solver.initial_cost},
              {"final_cost", r.solver.final_cost},   {"message", r.solver.message}};
  }
  return {
      {"status", fit::toString(r.status)},
      {"reason", r.status_reason.empty() ? json(nullptr) : json(r.status_reason)},
      {"model", f.formula},
      {"x", f.x_quantity},
      {"y", f.y_quantity},
      {"parameter_names", r.parameter_names},
      {"params", has_parameters ? params : json(nullptr)},
      {"fixed_params", fixed},
      {"fixed_params_source", fixed_source},
      {"covariance", covariance},
      {"se_scaled_by_reduced_chi2", r.errors_scaled},
      {"se_rule",
       "se: the larger of se_within (1/se^2 weights, scaled by chi2/dof when "
       "se_scaled_by_reduced_chi2) and se_case_jackknife (delete one case, >= 3 cases); "
       "the covariance is the within-fit one (bench/weighting-study)"},
      {"n_used", f.filter_report.n_kept},
      {"n_input", f.filter_report.n_input},
      {"n_excluded",
       {{"invalid", f.filter_report.n_invalid},
        {"below_range", f.filter_report.n_below_range},
        {"above_range", f.filter_report.n_above_range},
        {"se_too_large", f.filter_report.n_se_too_large}}},
      {"range",
       {{"x_greater_than", finiteOrNull(f.filter.x_greater_than)}, {"x_at_most", finiteOrNull(f.filter.x_at_most)}}},
      {"filter", {{"max_relative_se", finiteOrNull(f.filter.max_relative_se)}, {"description", f.filter_description}}},
      {"cases_missing", f.cases_missing},
      {"chi2", has_parameters ? json(r.chi2) : json(nullptr)},
      {"dof", r.dof},
      {"reduced_chi2", has_parameters ? finiteOrNull(r.reduced_chi2) : json(nullptr)},
      {"goodness", goodnessToJson(f)},
      {"replaced_by", f.replaced_by.empty() ? json(nullptr) : json(f.replaced_by)},
      {"replaces", f.replaces.empty() ? json(nullptr) : json(f.replaces)},
      {"choice", f.choice.empty() ? json(nullptr) : json(f.choice)},
      {"solver", solver}};
}

json rangeToJson(const fit::RangeSummary& r) {
  return {{"min", finiteOrNull(r.min)}, {"max", finiteOrNull(r.max)}, {"n_points", r.n_points}};
}

std::vector<std::vector<double>> curveRows(const std::vector<fit::CurvePoint>& curve) {
  std::vector<std::vector<double>> rows;
  for (const fit::CurvePoint& p : curve) rows.push_back({p.x, p.y, p.control});
  return rows;
}

}  // namespace io
