// Error models for pooled cases (fit/error_models.hpp): with per-case offsets from one
// law, the delete-one-case jackknife covers the truth about as often as an honest SE
// should, where the within-fit SE does not; the intrinsic scatter recovers an injected one.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fit/error_models.hpp"
#include "fit/power_law.hpp"

namespace {

// 4 cases, each over its own narrow band of I, offset from 2 I^1.9 by 1 + N(0, 0.05),
// with 2 % noise at the stated se (the incline-like scenario of bench/weighting-study).
std::vector<fit::DataPoint> offsetCases(std::mt19937_64& rng, double case_scatter) {
  std::normal_distribution<double> unit(0.0, 1.0);
  const double bands[4][2] = {{0.012, 0.02}, {0.018, 0.028}, {0.025, 0.035}, {0.032, 0.045}};
  std::vector<fit::DataPoint> points;
  for (int c = 0; c < 4; ++c) {
    const double offset = 1.0 + case_scatter * unit(rng);
    for (int k = 0; k < 30; ++k) {
      const double x = bands[c][0] + (bands[c][1] - bands[c][0]) * k / 29.0;
      const double exact = offset * 2.0 * std::pow(x, 1.9);
      points.push_back({x, exact * (1.0 + 0.02 * unit(rng)), 0.02 * exact, c});
    }
  }
  return points;
}

fit::FitSpec spec() {
  fit::FitSpec s;
  s.name = "eta_hat";
  s.initial_guess = {1.5, 1.8};
  return s;
}

}  // namespace

TEST(ErrorModels, TheCaseJackknifeCoversTheExponentWhenCasesAreOffset) {
  std::mt19937_64 rng(21);
  const fit::PowerLaw model{"m", "n"};
  int within = 0, jackknife = 0, draws = 0;
  for (int d = 0; d < 200; ++d) {
    const auto points = offsetCases(rng, 0.05);
    const fit::FitResult r = fit::fitWeightedLeastSquares(model, points, spec());
    if (r.status != fit::FitStatus::kOk) continue;
    const std::vector<double> jk = fit::caseJackknifeErrors(model, points, spec(), r.parameters);
    ASSERT_TRUE(std::isfinite(jk[1]));
    ++draws;
    within += std::fabs(r.parameters[1] - 1.9) < r.standard_errors[1] ? 1 : 0;
    jackknife += std::fabs(r.parameters[1] - 1.9) < jk[1] ? 1 : 0;
  }
  ASSERT_GT(draws, 190);
  EXPECT_LT(static_cast<double>(within) / draws, 0.3);  // the points are not independent
  // with 3 dof, P(|t| < 1) = 0.61; allow the draw's spread
  EXPECT_GT(static_cast<double>(jackknife) / draws, 0.55);
  EXPECT_LT(static_cast<double>(jackknife) / draws, 0.82);
}

TEST(ErrorModels, TheJackknifeNeedsThreeCases) {
  std::mt19937_64 rng(22);
  std::vector<fit::DataPoint> two;
  for (const fit::DataPoint& p : offsetCases(rng, 0.05))
    if (p.group < 2) two.push_back(p);
  const fit::PowerLaw model{"m", "n"};
  const fit::FitResult r = fit::fitWeightedLeastSquares(model, two, spec());
  EXPECT_TRUE(std::isnan(fit::caseJackknifeErrors(model, two, spec(), r.parameters)[0]));
}

TEST(ErrorModels, TheIntrinsicScatterRecoversAnInjectedOneAndGivesChi2PerDofOfOne) {
  // every point 2 % noise stated, 2 % + 6 % (in quadrature) actual: s ~ 0.06
  std::mt19937_64 rng(23);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<fit::DataPoint> points;
  for (int k = 0; k < 400; ++k) {
    const double x = 0.005 + 0.145 * k / 399.0;
    const double exact = 2.0 * std::pow(x, 1.9);
    const double actual = std::sqrt(0.02 * 0.02 + 0.06 * 0.06);
    points.push_back({x, exact * (1.0 + actual * unit(rng)), 0.02 * exact, 0});
  }
  const fit::ScatterFit f = fit::fitWithIntrinsicScatter(fit::PowerLaw{"m", "n"}, points, spec());
  EXPECT_NEAR(f.relative_scatter, 0.06, 0.008);
  EXPECT_NEAR(f.result.reduced_chi2, 1.0, 1e-3);
  EXPECT_NEAR(f.result.parameters[1], 1.9, 0.02);
}
