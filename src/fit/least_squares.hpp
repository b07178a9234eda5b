// Weighted least squares for the correlations of doc/DESIGN.md Sec. 6.
//
//   chi^2(p) = sum_k ((f(x_k; p) - y_k) / se_k)^2
//
// is minimised by Ceres (one residual r_k = (f - y_k)/se_k per point, i.e. weight
// 1/se_k, automatic derivatives). At the minimum ceres::Covariance gives
// C = (J^T J)^{-1}, the covariance if the standard errors se_k are exact. The DEM
// data scatter more than their standard errors (paper Sec. III.C: "the spread in the
// data is larger than the standard error"), so by default the reported covariance is
// C * chi^2/dof (LeastSquaresOptions::scale_errors_by_reduced_chi2); FitResult says
// which one it holds and always carries the unscaled standard errors as well.
//
// A fit that cannot be done is a result, not an exception, once the solver has run:
// FitResult::status is kOk, kOkAtBound (converged with some parameters on a bound:
// those are held there and the others' covariance is conditional on them),
// kOkNoCovariance (the solver converged but J^T J is singular, so the parameters
// are reported without standard errors) or kFailed (no
// usable Ceres solution, non-finite parameters, or a singular covariance without
// convergence), with status_reason saying why. Too few points for the parameters is
// found before solving and thrown as InsufficientDataError; unusable settings throw
// std::invalid_argument.
#pragma once
#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace fit {

// One observation: y measured at x with standard error se; group names the case it
// came from (an outlet or an angle), for models whose constants differ per case.
struct DataPoint {
  double x = 0.0;
  double y = 0.0;
  double se = 0.0;
  int group = 0;
};

struct ParameterBound {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

struct LeastSquaresOptions {
  bool scale_errors_by_reduced_chi2 = true;
  int max_iterations = 200;
  double function_tolerance = 1e-12;
  double parameter_tolerance = 1e-12;
  double gradient_tolerance = 1e-14;
};

struct FitSpec {
  std::string name;            // names the fit in reports and errors ("jop")
  std::string filter_summary;  // which filter produced the points and what it excluded
  std::vector<double> initial_guess;
  std::vector<ParameterBound> bounds;  // empty, or one per parameter
  LeastSquaresOptions options;
};

struct SolverSummary {
  std::string termination;  // ceres::TerminationTypeToString
  bool usable = false;      // ceres::Solver::Summary::IsSolutionUsable
  int iterations = 0;
  double initial_cost = 0.0;  // Ceres' cost, 0.5 * chi^2
  double final_cost = 0.0;
  std::string message;
};

enum class FitStatus { kOk, kOkAtBound, kOkNoCovariance, kFailed };
std::string toString(FitStatus status);  // "ok", "ok_at_bound", "ok_no_covariance", "failed"
bool hasCovariance(FitStatus status);    // kOk or kOkAtBound

// Where a fitted parameter ended: inside its bounds, or on one of them.
enum class BoundState { kFree, kAtLower, kAtUpper };

struct FitResult {
  std::string name;
  FitStatus status = FitStatus::kOk;
  std::string status_reason;  // empty for kOk; which parameters sit on a bound, why no
                              // covariance or why it failed (the fit's name is not repeated)
  std::vector<std::string> parameter_names;
  std::vector<double> parameters;
  std::vector<BoundState> bound_state;  // one per parameter once the solver has run
  // The next three are empty unless hasCovariance(status). A parameter held on its bound
  // has standard errors NaN and a zero row and column in the covariance.
  std::vector<double> standard_errors;           // sqrt(diag(covariance))
  std::vector<double> standard_errors_unscaled;  // sqrt(diag((J^T J)^{-1})): se_k taken as exact
  Eigen::MatrixXd covariance;                    // as reported (scaled when errors_scaled)
  bool errors_scaled = false;                    // covariance = (J^T J)^{-1} chi^2/dof
  double chi2 = 0.0;
  int dof = 0;  // points - parameters not on a bound
  double reduced_chi2 = 0.0;
  std::size_t n_points = 0;
  SolverSummary solver;
  bool solver_ran = false;  // false when the fit failed before Ceres was called
};

// Thrown when a filter leaves fewer points than parameters + 1 (no dof left to
// estimate the scatter); the message names the fit, the filter and the counts.
class InsufficientDataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
void checkInputs(const FitSpec& spec, const std::vector<DataPoint>& points, int num_parameters,
                 std::size_t num_names);
FitResult solveAndEstimate(ceres::Problem& problem, std::vector<double>& parameters,
                           const FitSpec& spec, std::size_t num_points,
                           std::vector<std::string> parameter_names);

template <class Model>
struct WeightedResidual {
  const Model* model;
  DataPoint point;
  template <class T>
  bool operator()(const T* parameters, T* residual) const {
    residual[0] = ((*model)(parameters, point.x, point.group) - T(point.y)) / T(point.se);
    return true;
  }
};
}  // namespace detail

// Model: static constexpr int kNumParameters; std::vector<std::string> parameterNames() const;
// template <class T> T operator()(const T* p, double x, int group) const.
template <class Model>
FitResult fitWeightedLeastSquares(const Model& model, const std::vector<DataPoint>& points,
                                  const FitSpec& spec) {
  constexpr int kN = Model::kNumParameters;
  const std::vector<std::string> names = model.parameterNames();
  detail::checkInputs(spec, points, kN, names.size());
  std::vector<double> parameters = spec.initial_guess;
  ceres::Problem problem;
  for (const DataPoint& point : points) {
    using Residual = detail::WeightedResidual<Model>;
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<Residual, 1, kN>(new Residual{&model, point}), nullptr,
        parameters.data());
  }
  return detail::solveAndEstimate(problem, parameters, spec, points.size(), names);
}

}  // namespace fit
