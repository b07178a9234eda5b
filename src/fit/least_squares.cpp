#include "fit/least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace fit {

std::string toString(FitStatus status) {
  switch (status) {
    case FitStatus::kOk: return "ok";
    case FitStatus::kOkAtBound: return "ok_at_bound";
    case FitStatus::kOkNoCovariance: return "ok_no_covariance";
    case FitStatus::kFailed: return "failed";
  }
  return "failed";
}

bool hasCovariance(FitStatus status) {
  return status == FitStatus::kOk || status == FitStatus::kOkAtBound;
}

namespace detail {

namespace {

// Ceres' bounded trust region projects onto the box, so a parameter the data push past
// a bound ends exactly on it; the tolerance only absorbs the last rounding.
BoundState boundState(double value, const ParameterBound& b) {
  auto on = [value](double bound) {
    return std::isfinite(bound) && std::fabs(value - bound) <= 1e-9 * std::max(1.0, std::fabs(bound));
  };
  if (on(b.lower)) return BoundState::kAtLower;
  if (on(b.upper)) return BoundState::kAtUpper;
  return BoundState::kFree;
}

// "I0 at its upper bound 10, b at its lower bound 0"
std::string describeBounds(const std::vector<std::string>& names, const std::vector<double>& values,
                           const std::vector<BoundState>& states) {
  std::ostringstream out;
  const char* separator = "";
  for (std::size_t k = 0; k < states.size(); ++k) {
    if (states[k] == BoundState::kFree) continue;
    out << separator << names[k] << " at its "
        << (states[k] == BoundState::kAtLower ? "lower" : "upper") << " bound " << values[k];
    separator = ", ";
  }
  return out.str();
}

}  // namespace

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
  // A parameter on a bound is not estimated by the data near the optimum: it is held
  // there (not counted in the dof) and the covariance of the others is conditional on it.
  std::vector<int> held;
  result.bound_state.assign(n, BoundState::kFree);
  for (int k = 0; k < static_cast<int>(spec.bounds.size()); ++k) {
    result.bound_state[k] = boundState(parameters[k], spec.bounds[k]);
    if (result.bound_state[k] != BoundState::kFree) held.push_back(k);
  }
  const std::string bound_text = describeBounds(result.parameter_names, parameters, result.bound_state);
  const int n_free = n - static_cast<int>(held.size());
  result.dof = static_cast<int>(num_points) - n_free;
  result.chi2 = 2.0 * summary.final_cost;  // Ceres minimises 0.5 * sum r^2
  result.reduced_chi2 = result.chi2 / result.dof;
  if (n_free == 0) {
    result.status = FitStatus::kOkNoCovariance;
    result.status_reason = "every parameter sits on a bound (" + bound_text + ")";
    return result;
  }
  if (!held.empty()) problem.SetManifold(block, new ceres::SubsetManifold(n, held));

  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = ceres::DENSE_SVD;  // tells a rank-deficient fit apart
  covariance_options.num_threads = 1;
  ceres::Covariance covariance(covariance_options);
  const std::vector<std::pair<const double*, const double*>> blocks = {{block, block}};
  if (!covariance.Compute(blocks, &problem)) {
    std::string singular = "parameter covariance is singular (parameters not "
                           "determined by the " + std::to_string(num_points) + " points";
    singular += held.empty() ? ")" : ", with " + bound_text + " held there)";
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
  const double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < n; ++k) {
    const bool free = result.bound_state[k] == BoundState::kFree;
    result.standard_errors_unscaled.push_back(free ? std::sqrt(c(k, k)) : kNaN);
    result.standard_errors.push_back(free ? std::sqrt(result.covariance(k, k)) : kNaN);
  }
  if (!held.empty()) {
    result.status = FitStatus::kOkAtBound;
    result.status_reason = bound_text + ", held there: the data do not place it inside its "
                           "bounds, and the other standard errors are conditional on it";
  }
  return result;
}

}  // namespace detail
}  // namespace fit
