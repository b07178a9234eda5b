// The remaining approach of a series to its asymptote, on series made from a known one:
// y(t) = y_inf - c exp(-t / tau) plus Gaussian noise, recorded every 0.1 time units.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cg/approach.hpp"

namespace cg {
namespace {

struct Series {
  std::vector<double> t, y;
};

Series approach(double y_inf, double c, double tau, double slope, double noise, double t0, double t1, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, noise);
  Series s;
  for (double t = t0; t <= t1 + 1e-9; t += 0.1) {
    s.t.push_back(t);
    s.y.push_back(y_inf - c * std::exp(-t / tau) + slope * t + gauss(rng));
  }
  return s;
}

TEST(Approach, NearItsAsymptoteTheGapAndTheRelaxationTimeAreRecovered) {
  // 10 - 2 exp(-t/100) over t = 100-400: the gap left at t = 400 is 2 exp(-4) = 0.0366, 0.37 %
  const Series s = approach(10.0, 2.0, 100.0, 0.0, 0.01, 100.0, 400.0, 3);
  const ApproachEstimate e = estimateApproach(s.t, s.y, 100.0, 400.0);
  const double truth = 2.0 * std::exp(-4.0) / 10.0;
  EXPECT_NEAR(e.remaining, truth, 0.2 * truth);
  EXPECT_NEAR(e.remaining, truth, 3.0 * e.remaining_se);
  EXPECT_LT(e.remaining_se, 0.2 * truth);
  EXPECT_LT(e.remaining_upper, 2.0 * truth);
  EXPECT_NEAR(e.relaxation_time, 100.0, 20.0);
  EXPECT_FALSE(e.unbounded);
}

TEST(Approach, FarFromItsAsymptoteTheGapIsLarge) {
  // 10 - 5 exp(-t/150) over t = 100-400: 5 exp(-8/3) / 10 = 3.5 % left, though the drift
  // over the last hundred is only 5 exp(-8/3) (1 - exp(-2/3)) / 10 = 1.7 %
  const Series s = approach(10.0, 5.0, 150.0, 0.0, 0.02, 100.0, 400.0, 5);
  const ApproachEstimate e = estimateApproach(s.t, s.y, 100.0, 400.0);
  const double truth = 5.0 * std::exp(-400.0 / 150.0) / 10.0;
  EXPECT_NEAR(e.remaining, truth, 0.25 * truth);
  EXPECT_GT(e.remaining_upper, 0.01) << "a 1 % bound must refuse it";
}

TEST(Approach, ADriftThatDoesNotSlowIsUnbounded) {
  // a steady rise of 1 % per 100 with no curvature: the span cannot say where it ends
  const Series s = approach(10.0, 0.0, 1.0, 1e-3, 0.01, 100.0, 400.0, 7);
  const ApproachEstimate e = estimateApproach(s.t, s.y, 100.0, 400.0);
  EXPECT_TRUE(e.unbounded);
}

TEST(Approach, ADriftThatDoesNotSlowHasAtLeastItsDriftTimesTheSpanToGo) {
  // 1 % per 100 over a span of 300 (batch centres 292.5 apart): what the span resolves
  // is about half the drift times the span, 1.4 %, with a small error
  const Series s = approach(10.0, 0.0, 1.0, 1e-3, 0.01, 100.0, 400.0, 7);
  const ApproachEstimate e = estimateApproach(s.t, s.y, 100.0, 400.0);
  const double mean_at_end = 10.0 + 0.4;
  EXPECT_GT(e.remaining, 0.4 * 1e-3 * 292.5 / mean_at_end);
  EXPECT_LT(e.remaining_se, 0.2 * e.remaining);
}

TEST(Approach, TheGapsStandardErrorCoversTheTruth) {
  // 10 - 1 exp(-t/80) over t = 100-300 with noise 0.02: the gap at t = 300, 0.24 %,
  // recovered within 3 standard errors in most of 40 series
  const double truth = std::exp(-300.0 / 80.0) / 10.0;
  int covered = 0;
  for (unsigned seed = 0; seed < 40; ++seed) {
    const Series s = approach(10.0, 1.0, 80.0, 0.0, 0.02, 100.0, 300.0, 100 + seed);
    const ApproachEstimate e = estimateApproach(s.t, s.y, 100.0, 300.0);
    if (std::fabs(e.remaining - truth) <= 3.0 * e.remaining_se) ++covered;
  }
  EXPECT_GE(covered, 34);
}

TEST(Approach, RefusesASpanTooShortForItsBatches) {
  const Series s = approach(10.0, 1.0, 50.0, 0.0, 0.01, 0.0, 3.0, 9);  // 31 records
  EXPECT_THROW(estimateApproach(s.t, s.y, 0.0, 3.0, 20), std::invalid_argument);
  EXPECT_THROW(estimateApproach(s.t, s.y, 0.0, 3.0, 5), std::invalid_argument);
}

}  // namespace
}  // namespace cg
