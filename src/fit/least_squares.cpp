#include "fit/least_squares.hpp"

#include <cmath>
#include <sstream>

namespace fit {

std::string toString(FitStatus status) {
  switch (status) {
    case FitStatus::kOk: return "ok";
    case FitStatus::kOkNoCovariance: return "ok_no_covariance";
    case FitStatus::kFailed: return "failed";
  }
  return "failed";
}

namespace detail {

void checkInputs(const FitSpec& spec, const std::vector<DataPoint>& points, int num_parameters,
                 std::size_t num_names) {
  const std::size_t n = static_cast<std::size_t>(num_parameters);
  if (num_names != n) {
    throw std::invalid_argument("fit '" + spec.name + "': model names " +
                                std::to_string(num_names) + " parameters but has " +
                                std::to_string(n));
  }
  if (spec.initial_guess.size() != n) {
    throw std::invalid_argument("fit '" + spec.name + "': initial_guess has " +
                                std::to_string(spec.initial_guess.size()) +
                                " values, the model needs " + std::to_string(n));
  }
  if (!spec.bounds.empty() && spec.bounds.size() != n) {
    throw std::invalid_argument("fit '" + spec.name + "': bounds has " +
                                std::to_string(spec.bounds.size()) +
                                " entries, allowed: 0 or " + std::to_string(n));
  }
  for (std::size_t k = 0; k < spec.bounds.size(); ++k) {
    const ParameterBound& b = spec.bounds[k];
    const double p0 = spec.initial_guess[k];
    if (!(b.lower < b.upper) || !(p0 >= b.lower && p0 <= b.upper)) {
      std::ostringstream msg;
      msg << "fit '" << spec.name << "': parameter " << k << " initial guess " << p0
          << " must lie in bounds [" << b.lower << ", " << b.upper << "] with lower < upper";
      throw std::invalid_argument(msg.str());
    }
  }
  if (points.size() < n + 1) {
    std::ostringstream msg;
    msg << "fit '" << spec.name << "': the filter (" << spec.filter_summary << ") left "
        << points.size() << " points, at least " << n + 1 << " needed for " << n
        << " parameters";
    throw InsufficientDataError(msg.str());
  }
  for (const DataPoint& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !(p.se > 0.0) || !std::isfinite(p.se)) {
      std::ostringstream msg;
      msg << "fit '" << spec.name << "': point (x " << p.x << ", y " << p.y << ", se " << p.se
          << ") is not finite or has se <= 0 (allowed: finite x, y and 0 < se < inf)";
      throw std::invalid_argument(msg.str());
    }
  }
}

FitResult solveAndEstimate(ceres::Problem& problem, std::vector<double>& parameters,
                           const FitSpec& spec, std::size_t num_points,
                           std::vector<std::string> parameter_names) {
  const int n = static_cast<int>(parameters.size());
  double* block = parameters.data();
  for (int k = 0; k < static_cast<int>(spec.bounds.size()); ++k) {
    if (std::isfinite(spec.bounds[k].lower)) problem.SetParameterLowerBound(block, k, spec.bounds[k].lower);
    if (std::isfinite(spec.bounds[k].upper)) problem.SetParameterUpperBound(block, k, spec.bounds[k].upper);
  }

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = spec.options.max_iterations;
  options.function_tolerance = spec.options.function_tolerance;
  options.parameter_tolerance = spec.options.parameter_tolerance;
  options.gradient_tolerance = spec.options.gradient_tolerance;
  options.num_threads = 1;  // results must not depend on the thread count
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  FitResult result;
  result.name = spec.name;
  result.parameter_names = std::move(parameter_names);
  result.parameters = parameters;
  result.n_points = num_points;
  result.solver.termination = ceres::TerminationTypeToString(summary.termination_type);
  result.solver.usable = summary.IsSolutionUsable();
  result.solver.iterations = static_cast<int>(summary.iterations.size());
  result.solver.initial_cost = summary.initial_cost;
  result.solver.final_cost = summary.final_cost;
  result.solver.message = summary.message;
  result.solver_ran = true;
  result.dof = static_cast<int>(num_points) - n;
  if (!result.solver.usable) {
    result.status = FitStatus::kFailed;
    result.status_reason = "Ceres gave no usable solution (" + result.solver.termination +
                           ": " + summary.message + ")";
    return result;
  }
  for (int k = 0; k < n; ++k) {
    if (!std::isfinite(parameters[k]) || !std::isfinite(summary.final_cost)) {
      result.status = FitStatus::kFailed;
      result.status_reason =
          "Ceres ended with non-finite parameters or cost (" + result.solver.termination + ")";
      return result;
    }
  }
  result.chi2 = 2.0 * summary.final_cost;  // Ceres minimises 0.5 * sum r^2
  result.reduced_chi2 = result.chi2 / result.dof;

  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = ceres::DENSE_SVD;  // tells a rank-deficient fit apart
  covariance_options.num_threads = 1;
  ceres::Covariance covariance(covariance_options);
  const std::vector<std::pair<const double*, const double*>> blocks = {{block, block}};
  if (!covariance.Compute(blocks, &problem)) {
    const std::string singular = "parameter covariance is singular (parameters not "
                                 "determined by the " + std::to_string(num_points) + " points)";
    // Converged parameters are still a result (without standard errors); parameters the
    // solver stopped on before converging, with a singular J^T J, are not.
    if (summary.termination_type == ceres::CONVERGENCE) {
      result.status = FitStatus::kOkNoCovariance;
      result.status_reason = singular;
    } else {
      result.status = FitStatus::kFailed;
      result.status_reason = singular + " and Ceres did not converge (" +
                             result.solver.termination + ": " + summary.message + ")";
    }
    return result;
  }
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c(n, n);
  covariance.GetCovarianceBlock(block, block, c.data());
  const double scale = spec.options.scale_errors_by_reduced_chi2 ? result.reduced_chi2 : 1.0;
  result.errors_scaled = spec.options.scale_errors_by_reduced_chi2;
  result.covariance = c * scale;
  for (int k = 0; k < n; ++k) {
    result.standard_errors_unscaled.push_back(std::sqrt(c(k, k)));
    result.standard_errors.push_back(std::sqrt(result.covariance(k, k)));
  }
  return result;
}

}  // namespace detail
}  // namespace fit
