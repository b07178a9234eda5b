#include "fit/least_squares.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fit/saturating_law.hpp"
#include "fit/power_law.hpp"

namespace {

// y = 2 x^1.5 without noise at five x, se = 0.01.
std::vector<fit::DataPoint> exactPowerLawPoints() {
  std::vector<fit::DataPoint> points;
  for (double x : {0.5, 1.0, 1.5, 2.0, 3.0}) points.push_back({x, 2.0 * std::pow(x, 1.5), 0.01, 0});
  return points;
}

TEST(LeastSquares, TooFewPointsGivesClearError) {
  fit::FitSpec spec;
  spec.name = "jop";
  spec.filter_summary = "I > 0.02, se/|mu| < 0.02; kept 3 of 40";
  spec.initial_guess = {0.3, 0.6, 0.1};
  const std::vector<fit::DataPoint> points = {{0.03, 0.35, 0.01, 0}, {0.05, 0.4, 0.01, 0},
                                              {0.08, 0.45, 0.01, 0}};
  try {
    fit::fitWeightedLeastSquares(fit::jopFriction(), points, spec);
    FAIL() << "3 points for 3 parameters must throw";
  } catch (const fit::InsufficientDataError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'jop'"), std::string::npos) << what;
    EXPECT_NE(what.find("I > 0.02"), std::string::npos) << what;
    EXPECT_NE(what.find("left 3 points"), std::string::npos) << what;
    EXPECT_NE(what.find("at least 4 needed"), std::string::npos) << what;  // 3 parameters + 1
  }
}

TEST(LeastSquares, NoPointsAtAllGivesTheSameError) {
  fit::FitSpec spec;
  spec.name = "u_bar";
  spec.initial_guess = {1.0, 1.0};
  EXPECT_THROW(fit::fitWeightedLeastSquares(fit::PowerLaw{"g", "h"}, {}, spec),
               fit::InsufficientDataError);
}

TEST(LeastSquares, ExactDataGiveZeroChi2AndExactParameters) {
  // y = 2 x^1.5 without noise, se = 0.01: chi^2 = 0 at the truth.
  const std::vector<fit::DataPoint> points = exactPowerLawPoints();
  fit::FitSpec spec;
  spec.name = "exact";
  spec.initial_guess = {1.0, 1.0};
  spec.options.scale_errors_by_reduced_chi2 = false;
  const fit::FitResult r = fit::fitWeightedLeastSquares(fit::PowerLaw{"a", "b"}, points, spec);
  EXPECT_NEAR(r.parameters[0], 2.0, 1e-8);
  EXPECT_NEAR(r.parameters[1], 1.5, 1e-8);
  EXPECT_LT(r.chi2, 1e-12);
  EXPECT_EQ(r.dof, 3);  // 5 points - 2 parameters
  EXPECT_FALSE(r.errors_scaled);
  EXPECT_EQ(r.standard_errors, r.standard_errors_unscaled);
  EXPECT_GT(r.solver.iterations, 0);
  EXPECT_EQ(r.parameter_names, (std::vector<std::string>{"a", "b"}));
}

TEST(LeastSquares, LinearModelCovarianceMatchesClosedForm) {
  // Exact y = 3 x (A = 3, B = 1) at x = 1, 2, 4, se = 0.1: dy/dA = x^B = x,
  // dy/dB = A x^B ln x = 3 x ln x, so C = (J^T J)^{-1} with rows J_k = (x, 3 x ln x)/se.
  std::vector<fit::DataPoint> points;
  for (double x : {1.0, 2.0, 4.0}) points.push_back({x, 3.0 * x, 0.1, 0});
  fit::FitSpec spec;
  spec.name = "closed_form";
  spec.initial_guess = {1.0, 0.5};
  spec.options.scale_errors_by_reduced_chi2 = false;
  const fit::FitResult r = fit::fitWeightedLeastSquares(fit::PowerLaw{"A", "B"}, points, spec);
  Eigen::Matrix2d jtj = Eigen::Matrix2d::Zero();
  for (const fit::DataPoint& p : points) {
    const Eigen::Vector2d row(p.x / p.se, 3.0 * p.x * std::log(p.x) / p.se);
    jtj += row * row.transpose();
  }
  const Eigen::Matrix2d expected = jtj.inverse();
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      EXPECT_NEAR(r.covariance(i, j), expected(i, j), 1e-8 * std::fabs(expected(0, 0)));
    }
  }
}

TEST(LeastSquares, BoundsHoldAndBadInitialGuessIsRejected) {
  // Data want B = 1.5; an upper bound of 1.2 must hold.
  const std::vector<fit::DataPoint> points = exactPowerLawPoints();
  fit::FitSpec spec;
  spec.name = "bounded";
  spec.initial_guess = {1.0, 1.0};
  spec.bounds = {fit::ParameterBound{}, fit::ParameterBound{0.0, 1.2}};
  const fit::FitResult r = fit::fitWeightedLeastSquares(fit::PowerLaw{"a", "b"}, points, spec);
  EXPECT_LE(r.parameters[1], 1.2 + 1e-12);
  EXPECT_GT(r.parameters[1], 1.19);  // pinned at the bound
  spec.initial_guess = {1.0, 2.0};   // outside [0, 1.2]
  EXPECT_THROW(fit::fitWeightedLeastSquares(fit::PowerLaw{"a", "b"}, points, spec),
               std::invalid_argument);
  spec.initial_guess = {1.0};  // wrong length
  EXPECT_THROW(fit::fitWeightedLeastSquares(fit::PowerLaw{"a", "b"}, points, spec),
               std::invalid_argument);
}

TEST(LeastSquares, ParameterOnABoundIsHeldThereAndTheOthersGetConditionalErrors) {
  // Exact y = 2 x^1.5, se = 0.01, b capped at 1.2: b ends on its bound, and a's error is
  // that of the one-parameter fit y = a x^1.2, var(a) = 1 / sum (x^1.2 / se)^2 (unscaled).
  const std::vector<fit::DataPoint> points = exactPowerLawPoints();
  fit::FitSpec spec;
  spec.name = "held";
  spec.initial_guess = {1.0, 1.0};
  spec.bounds = {fit::ParameterBound{}, fit::ParameterBound{0.0, 1.2}};
  const fit::FitResult r = fit::fitWeightedLeastSquares(fit::PowerLaw{"a", "b"}, points, spec);
  ASSERT_EQ(r.status, fit::FitStatus::kOkAtBound) << r.status_reason;
  EXPECT_EQ(fit::toString(r.status), "ok_at_bound");
  EXPECT_TRUE(fit::hasCovariance(r.status));
  EXPECT_NE(r.status_reason.find("b at its upper bound 1.2"), std::string::npos) << r.status_reason;
  ASSERT_EQ(r.bound_state.size(), 2u);
  EXPECT_EQ(r.bound_state[0], fit::BoundState::kFree);
  EXPECT_EQ(r.bound_state[1], fit::BoundState::kAtUpper);
  EXPECT_EQ(r.dof, 4);  // 5 points - 1 free parameter
  double sum = 0.0;
  for (const fit::DataPoint& p : points) sum += std::pow(std::pow(p.x, 1.2) / p.se, 2);
  EXPECT_NEAR(r.standard_errors_unscaled[0], 1.0 / std::sqrt(sum), 1e-9 / std::sqrt(sum));
  EXPECT_TRUE(std::isnan(r.standard_errors[1]));
  EXPECT_EQ(r.covariance(1, 1), 0.0);
  EXPECT_EQ(r.covariance(0, 1), 0.0);
}

TEST(LeastSquares, EveryParameterOnABoundGivesOkNoCovariance) {
  const std::vector<fit::DataPoint> points = exactPowerLawPoints();
  fit::FitSpec spec;
  spec.name = "all_held";
  spec.initial_guess = {1.0, 1.0};
  spec.bounds = {fit::ParameterBound{0.0, 1.5}, fit::ParameterBound{0.0, 1.2}};  // both below the truth
  const fit::FitResult r = fit::fitWeightedLeastSquares(fit::PowerLaw{"a", "b"}, points, spec);
  EXPECT_EQ(r.status, fit::FitStatus::kOkNoCovariance) << r.status_reason;
  EXPECT_NE(r.status_reason.find("every parameter"), std::string::npos) << r.status_reason;
  EXPECT_EQ(r.bound_state, (std::vector<fit::BoundState>{fit::BoundState::kAtUpper,
                                                         fit::BoundState::kAtUpper}));
  EXPECT_TRUE(r.standard_errors.empty());
}

TEST(LeastSquares, UndeterminedParameterGivesOkNoCovariance) {
  // y = a x^b at x = 1 only: y = a whatever b, so dy/db = a x^b ln x = 0 and J^T J is
  // singular. The solver converges to a = 2 (y = 2 at every point) and leaves b at its
  // initial guess (zero gradient).
  std::vector<fit::DataPoint> points(4, fit::DataPoint{1.0, 2.0, 0.01, 0});
  fit::FitSpec spec;
  spec.name = "undetermined";
  spec.initial_guess = {1.0, 0.7};
  const fit::FitResult r = fit::fitWeightedLeastSquares(fit::PowerLaw{"a", "b"}, points, spec);
  EXPECT_EQ(r.status, fit::FitStatus::kOkNoCovariance) << r.status_reason;
  EXPECT_NE(r.status_reason.find("singular"), std::string::npos) << r.status_reason;
  EXPECT_NEAR(r.parameters[0], 2.0, 1e-8);
  EXPECT_EQ(r.parameters[1], 0.7);
  EXPECT_TRUE(r.standard_errors.empty());
  EXPECT_EQ(r.covariance.size(), 0);
  EXPECT_TRUE(r.solver_ran);
  EXPECT_EQ(fit::toString(r.status), "ok_no_covariance");
}

TEST(LeastSquares, DeterminedFitHasStatusOk) {
  std::vector<fit::DataPoint> points;
  for (double x : {0.5, 1.0, 2.0}) points.push_back({x, 2.0 * std::pow(x, 1.5), 0.01, 0});
  fit::FitSpec spec;
  spec.name = "determined";
  spec.initial_guess = {1.0, 1.0};
  const fit::FitResult r = fit::fitWeightedLeastSquares(fit::PowerLaw{"a", "b"}, points, spec);
  EXPECT_EQ(r.status, fit::FitStatus::kOk);
  EXPECT_TRUE(r.status_reason.empty());
  EXPECT_EQ(r.standard_errors.size(), 2u);  // one per parameter
}

}  // namespace
