// Goodness of fit (fit/goodness_of_fit.hpp): the right model with the right errors
// passes with chi2/dof near 1 and standard errors that cover the truth about 68 % of the
// time; a model of the wrong shape, or data with case offsets, is flagged.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fit/goodness_of_fit.hpp"
#include "fit/saturating_law.hpp"
#include "fit/power_law.hpp"
#include "synthetic_data.hpp"

namespace {

fit::FitSpec powerLawSpec() {
  fit::FitSpec spec;
  spec.name = "power";
  spec.initial_guess = {1.0, 1.0};
  return spec;
}

std::vector<double> modelAt(const fit::PowerLaw& model, const fit::FitResult& r,
                            const std::vector<fit::DataPoint>& points) {
  std::vector<double> values;
  for (const fit::DataPoint& p : points) values.push_back(model(r.parameters.data(), p.x, p.group));
  return values;
}

}  // namespace

TEST(GoodnessOfFit, RunsStatisticOfKnownSequences) {
  std::size_t runs = 0;
  // ++--: 2 runs; mu = 1 + 2*2*2/4 = 3, sigma^2 = (3 - 1)(3 - 2)/3 = 2/3
  EXPECT_NEAR(fit::runsStatistic({true, true, false, false}, &runs), (2.0 - 3.0) / std::sqrt(2.0 / 3.0), 1e-12);
  EXPECT_EQ(runs, 2u);
  EXPECT_GT(fit::runsStatistic({true, false, true, false, true, false}), 0.0);  // more runs than chance
  EXPECT_EQ(fit::runsStatistic({true, true, true}), 0.0);                      // one sign: no test
}

TEST(GoodnessOfFit, TheRightModelWithRightErrorsIsGoodAndItsErrorsCoverTheTruth) {
  // 1/eta_hat = m I^n with 2 % noise at the stated se, 60 points over I = 0.01-0.15
  const fit::PowerLaw model{"m", "n"};
  const std::vector<double> truth = {2.0, 1.9};
  const std::vector<double> xs = fit_test::linspace(0.01, 0.15, 60);
  std::mt19937_64 rng(11);
  const int draws = 300;
  int good = 0, covered = 0;
  double mean_reduced = 0.0;
  for (int d = 0; d < draws; ++d) {
    const auto points = fit_test::noisyPoints(model, truth, xs, {}, 0.02, rng);
    const fit::FitResult r = fit::fitWeightedLeastSquares(model, points, powerLawSpec());
    const fit::GoodnessOfFit g = fit::assessGoodness(points, modelAt(model, r, points), r.dof);
    good += g.good() ? 1 : 0;
    mean_reduced += g.reduced_chi2 / draws;
    covered += std::fabs(r.parameters[1] - truth[1]) < r.standard_errors[1] ? 1 : 0;
  }
  EXPECT_NEAR(mean_reduced, 1.0, 0.05);
  EXPECT_GT(good, 0.95 * draws);  // each test rejects a right model ~0.1 % of the time
  const double coverage = static_cast<double>(covered) / draws;
  EXPECT_GT(coverage, 0.60);
  EXPECT_LT(coverage, 0.76);
}

TEST(GoodnessOfFit, AModelOfTheWrongShapeIsFlaggedPoor) {
  // mu(I) of Jop's saturating law, fitted with a power law: the residuals run in long
  // stretches of one sign along I and chi2/dof is far above its limit
  const fit::SaturatingLaw jop = fit::jopFriction();
  const std::vector<double> truth = {0.36, 0.62, 0.08};
  const std::vector<double> xs = fit_test::linspace(0.005, 0.4, 80);
  std::mt19937_64 rng(12);
  const auto points = fit_test::noisyPoints(jop, truth, xs, {}, 0.005, rng);
  const fit::PowerLaw power{"a", "b"};
  const fit::FitResult r = fit::fitWeightedLeastSquares(power, points, powerLawSpec());
  const fit::GoodnessOfFit g = fit::assessGoodness(points, modelAt(power, r, points), r.dof);
  EXPECT_FALSE(g.good()) << g.verdict;
  EXPECT_FALSE(g.runs_ok) << g.verdict;
  EXPECT_FALSE(g.chi2_ok) << g.verdict;
  EXPECT_EQ(g.verdict.rfind("poor:", 0), 0u);
}

TEST(GoodnessOfFit, ACaseOffsetShowsInThatCasesMeanResidual) {
  // two cases of the same law, the second 5 % high with 1 % errors: fitted together,
  // each case's mean normalised residual is far from 0, with opposite signs
  const fit::PowerLaw model{"m", "n"};
  const std::vector<double> xs = fit_test::linspace(0.01, 0.15, 40);
  std::mt19937_64 rng(13);
  std::vector<fit::DataPoint> points = fit_test::noisyPoints(model, {2.0, 1.9}, xs, {}, 0.01, rng);
  for (fit::DataPoint p : fit_test::noisyPoints(model, {2.1, 1.9}, xs, {}, 0.01, rng)) {
    p.group = 1;
    points.push_back(p);
  }
  const fit::FitResult r = fit::fitWeightedLeastSquares(model, points, powerLawSpec());
  const fit::GoodnessOfFit g = fit::assessGoodness(points, modelAt(model, r, points), r.dof);
  ASSERT_EQ(g.by_case.size(), 2u);
  EXPECT_LT(g.by_case[0].mean_z, -2.0);
  EXPECT_GT(g.by_case[1].mean_z, 2.0);
  EXPECT_FALSE(g.chi2_ok) << g.verdict;
}

TEST(GoodnessOfFit, BadInputIsRefused) {
  EXPECT_THROW(fit::assessGoodness({{0.1, 1.0, 0.1, 0}}, {}, 1), std::invalid_argument);
  EXPECT_THROW(fit::assessGoodness({{0.1, 1.0, 0.1, 0}}, {1.0}, 0), std::invalid_argument);
}
