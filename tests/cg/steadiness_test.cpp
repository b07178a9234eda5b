// The steadiness criterion (cg/steadiness.hpp) on series whose drift is known.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cg/steadiness.hpp"

namespace {

// Records every dt over [0, t_end] of f(t) + AR(1) noise of standard deviation sigma
// and correlation time tau (tau = 0: white).
struct Series {
  std::vector<double> t, y;
};
template <typename F>
Series sampled(F f, double t_end, double dt, double sigma, double tau, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  const double rho = tau > 0.0 ? std::exp(-dt / tau) : 0.0;
  Series s;
  double e = sigma * normal(rng);
  for (double t = 0.0; t <= t_end + 1e-9; t += dt) {
    s.t.push_back(t);
    s.y.push_back(f(t) + e);
    e = rho * e + sigma * std::sqrt(1.0 - rho * rho) * normal(rng);
  }
  return s;
}

dem::SteadyConfig criterion(double max_rate) {
  dem::SteadyConfig c;
  c.window = 50.0;
  c.max_drift_rate = max_rate;
  c.significance = 3.0;
  c.check_interval = 5.0;
  return c;
}

// Feeds kinetic energy = mean speed = f(t), recorded every 0.1 up to t_end, to the
// monitor; returns the time it first said steady (-1: never).
template <typename F>
double spinUp(F f, cg::SpinUpMonitor& monitor, double t_end = 300.0) {
  cg::TimeSeries s;
  for (int k = 0; k <= static_cast<int>(std::lround(10.0 * t_end)); ++k) {
    const double t = 0.1 * k;
    s.time.push_back(t);
    s.kinetic_energy.push_back(f(t));
    s.mean_speed.push_back(f(t));
    if (monitor.check(s, t)) return t;
  }
  return -1.0;
}

}  // namespace

TEST(Steadiness, TheDriftOfAnExactLineAndOfAConstant) {
  std::vector<double> t, rising, flat;
  for (int k = 0; k <= 100; ++k) {
    t.push_back(50.0 + 0.5 * k);              // window [50, 100]
    rising.push_back(2.0 + 0.01 * t.back());  // mean over the window 2 + 0.01 * 75 = 2.75
    flat.push_back(3.0);
  }
  // slope 0.01 over 50 time units: 0.5 change, relative to the mean 2.75; batch means of
  // an exact line lie on it, so the rate is exact and its standard error zero
  const cg::DriftEstimate d = cg::measureDrift(t, rising, 50.0, 100.0);
  EXPECT_NEAR(d.rate * 50.0, 0.5 / 2.75, 1e-12);
  EXPECT_NEAR(d.standard_error, 0.0, 1e-12);
  EXPECT_NEAR(cg::measureDrift(t, flat, 50.0, 100.0).rate, 0.0, 1e-12);
  EXPECT_THROW(cg::measureDrift(t, flat, 200.0, 300.0), std::invalid_argument);
}

TEST(Steadiness, AConstantWithNoiseIsSteadyAndItsRateIsNearZero) {
  std::mt19937_64 rng(1);
  const Series s = sampled([](double) { return 10.0; }, 100.0, 0.1, 0.5, 0.0, rng);
  const cg::DriftEstimate d = cg::measureDrift(s.t, s.y, 0.0, 100.0);
  EXPECT_NEAR(d.mean, 10.0, 0.05);
  // white noise 0.5 on 1001 records: the slope's error is ~ 0.5 / sqrt(1001 * 100^2 / 12) / 10
  EXPECT_LT(std::fabs(d.rate), 4.0 * d.standard_error);
  EXPECT_LT(d.standard_error, 2e-4);
  EXPECT_TRUE(cg::isSteady(d, criterion(2e-4)));
}

TEST(Steadiness, ARampIsNotSteadyAndItsRateIsRecovered) {
  std::mt19937_64 rng(2);
  // y = 10 + 0.1 t: rate = 0.1 / mean, mean over [0, 100] = 15
  const Series s = sampled([](double t) { return 10.0 + 0.1 * t; }, 100.0, 0.1, 0.5, 0.0, rng);
  const cg::DriftEstimate d = cg::measureDrift(s.t, s.y, 0.0, 100.0);
  EXPECT_NEAR(d.rate, 0.1 / 15.0, 0.03 * 0.1 / 15.0);
  EXPECT_FALSE(cg::isSteady(d, criterion(2e-4)));
  // a limit above the drift accepts it
  EXPECT_TRUE(cg::isSteady(d, criterion(1e-2)));
}

TEST(Steadiness, TheStandardErrorCoversTheTruthForCorrelatedNoise) {
  // AR(1) noise with a correlation time of 1 (10 records) and no drift: with 10 batch
  // means and 8 dof, |rate| < se about 65 % of the time (Student t, 8 dof).
  std::mt19937_64 rng(3);
  int covered = 0;
  const int draws = 400;
  for (int k = 0; k < draws; ++k) {
    const Series s = sampled([](double) { return 5.0; }, 100.0, 0.1, 0.5, 1.0, rng);
    const cg::DriftEstimate d = cg::measureDrift(s.t, s.y, 0.0, 100.0);
    if (std::fabs(d.rate) < d.standard_error) ++covered;
  }
  const double fraction = static_cast<double>(covered) / draws;
  EXPECT_GT(fraction, 0.57);
  EXPECT_LT(fraction, 0.73);
}

TEST(Steadiness, TheCorrelationTimeOfAnAR1SeriesIsRecovered) {
  std::mt19937_64 rng(4);
  const Series s = sampled([](double) { return 1.0; }, 2000.0, 0.1, 0.1, 2.0, rng);
  EXPECT_NEAR(cg::correlationTime(s.t, s.y, 0.0, 2000.0), 2.0, 0.4);
}

TEST(Steadiness, ADischargeAtAConstantRateIsSteadyWithThatMean) {
  cg::TimeSeries s;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  double mass = 0.0;
  for (int k = 0; k <= 500; ++k) {
    s.time.push_back(0.1 * k);
    s.kinetic_energy.push_back(100.0 + normal(rng));
    s.mean_speed.push_back(1.0 + 0.01 * normal(rng));
    s.discharged_mass.push_back(mass);
    mass += 0.1 * 50.0 + 0.5 * normal(rng);  // 50 per unit time
  }
  const cg::RunVerdict v = cg::assessSteadiness(s, 10.0, 50.0, criterion(2e-4), true);
  ASSERT_EQ(v.series.size(), 3u);
  EXPECT_EQ(v.series[2].name, "discharge_rate");
  EXPECT_NEAR(v.series[2].drift.mean, 50.0, 0.5);
  EXPECT_TRUE(v.steady);
  // a window with too few records cannot be judged: not steady, and it says why
  const cg::RunVerdict short_window = cg::assessSteadiness(s, 10.0, 10.5, criterion(2e-4), true);
  EXPECT_FALSE(short_window.steady);
  EXPECT_FALSE(short_window.series[0].undetermined.empty());
}

TEST(Steadiness, AStartUpTransientIsNeverJudged) {
  // a fill that falls and collapses (a smooth rise and fall over t < 20), then a plateau:
  // the windows judged start two windows (2 x 50) after the start at the earliest
  cg::SpinUpMonitor monitor(criterion(2e-4), false, 0.0);
  const double stopped =
      spinUp([](double t) { return 1.0 + (t < 20.0 ? 5.0 * std::sin(M_PI * t / 20.0) : 0.0); }, monitor);
  EXPECT_GE(stopped, 100.0 - 1e-9);
  EXPECT_GE(monitor.lastVerdict().t_start, 20.0);
}

TEST(Steadiness, ASpinUpStopsWhenTheApproachIsBelowTheLimit) {
  // y = 1 - exp(-t/20): over a trailing window of 50 the relative rate is about
  // exp(-(t - 25)/20)/20, which falls below 1e-3 near t = 103; checks every 5.
  cg::SpinUpMonitor monitor(criterion(1e-3), false, 0.0);
  const double stopped = spinUp([](double t) { return 1.0 - std::exp(-t / 20.0); }, monitor);
  ASSERT_TRUE(monitor.steady());
  EXPECT_EQ(monitor.steadyTime(), stopped);
  EXPECT_GT(stopped, 95.0);
  EXPECT_LT(stopped, 130.0);
  EXPECT_TRUE(monitor.lastVerdict().steady);
}

TEST(Steadiness, ASlowApproachPassesTheDriftLimitButNotTheRemainingApproach) {
  // y = 10 - 2 exp(-t/150) + noise: the trailing window's relative rate,
  // about 1.3e-3 exp(-t/150), is under 2 % per 100 from t = 280 on, when 3 % is still
  // to go; the gap falls to 1 % at t = 450. Judged over 4 windows of 50 as well, the
  // spin-up must wait for it.
  std::mt19937_64 rng(11);
  const Series noisy = sampled([](double t) { return 10.0 - 2.0 * std::exp(-t / 150.0); }, 800.0, 0.1, 0.005,
                               0.0, rng);
  auto f = [&noisy](double t) { return noisy.y[static_cast<std::size_t>(std::lround(10.0 * t))]; };
  cg::SpinUpMonitor by_drift(criterion(2e-4), false, 0.0);
  const double drift_stop = spinUp(f, by_drift, 800.0);
  EXPECT_GT(drift_stop, 230.0);
  EXPECT_LT(drift_stop, 340.0);

  dem::SteadyConfig c = criterion(2e-4);
  c.max_remaining = 0.01;
  c.approach_windows = 4.0;
  cg::SpinUpMonitor by_approach(c, false, 0.0);
  const double approach_stop = spinUp(f, by_approach, 800.0);
  ASSERT_TRUE(by_approach.steady());
  EXPECT_GT(approach_stop, 400.0);
  EXPECT_LT(approach_stop, 560.0);
  const double gap_left = 2.0 * std::exp(-approach_stop / 150.0) / (10.0 - 2.0 * std::exp(-approach_stop / 150.0));
  EXPECT_LT(gap_left, 0.015);
  for (const cg::SeriesVerdict& v : by_approach.lastVerdict().series) {
    EXPECT_TRUE(v.close_enough) << v.name;
    EXPECT_NEAR(v.approach.remaining, gap_left, 0.004) << v.name;
  }
}

TEST(Steadiness, AnApproachThatCannotBeEstimatedIsNotSteadyWhereItIsJudged) {
  // a window of 3 batches' worth of records: drift measurable, approach not (< 40 records)
  std::vector<double> t, y;
  for (int k = 0; k <= 30; ++k) t.push_back(k), y.push_back(1.0);
  cg::TimeSeries s;
  s.time = t;
  s.kinetic_energy = y;
  s.mean_speed = y;
  dem::SteadyConfig c = criterion(2e-4);
  EXPECT_TRUE(cg::assessSteadiness(s, 0.0, 30.0, c, false).steady);
  c.max_remaining = 0.01;
  const cg::RunVerdict v = cg::assessSteadiness(s, 0.0, 30.0, c, false);
  EXPECT_FALSE(v.steady);
  for (const cg::SeriesVerdict& x : v.series) EXPECT_FALSE(x.approach_undetermined.empty()) << x.name;
}

TEST(Steadiness, ASpinUpExtrapolatedToItsAsymptoteIsSteadySoonerAndThere) {
  // y relaxes to 10 with tau = 150 from y = 1, and the caller scales y when told to (a
  // flow scaled to where it is heading). Windows of 50: the extrapolation is due at
  // t = 6 x 50 = 300, with 10 - 9 exp(-2) = 8.78 reached; it lands within 1 % of 10,
  // and the spin-up is steady at its first check after, two windows on.
  for (const double extrapolate_at : {0.0, 6.0}) {
    SCOPED_TRACE(extrapolate_at);
    dem::SteadyConfig c = criterion(2e-4);
    c.max_remaining = 0.01;
    c.extrapolate_at = extrapolate_at;
    cg::SpinUpMonitor monitor(c, false, 0.0);
    std::mt19937_64 rng(5);
    std::normal_distribution<double> normal(0.0, 0.005);
    cg::TimeSeries s;
    double y = 1.0, stopped = -1.0;
    for (int k = 0; k <= 10000 && stopped < 0.0; ++k) {
      const double t = 0.1 * k;
      s.time.push_back(t);
      s.kinetic_energy.push_back(y + normal(rng));
      s.mean_speed.push_back(s.kinetic_energy.back());
      if (monitor.check(s, t)) stopped = t;
      y *= monitor.takeExtrapolation();
      y += 0.1 * (10.0 - y) / 150.0;
    }
    ASSERT_GT(stopped, 0.0);
    if (extrapolate_at == 0.0) {
      EXPECT_LT(monitor.extrapolationTime(), 0.0);
      EXPECT_GT(stopped, 600.0);  // 1 % left only from t = 670
    } else {
      EXPECT_NEAR(monitor.extrapolationTime(), 300.0, 1e-6);
      EXPECT_NEAR(monitor.extrapolationFactor(), 10.0 / (10.0 - 9.0 * std::exp(-2.0)), 0.01);
      EXPECT_NEAR(stopped, 400.0, 1e-6);
      EXPECT_GE(monitor.lastVerdict().t_start, 300.0);
    }
    EXPECT_NEAR(y, 10.0, 0.15);  // 1 % + 3 se
  }
}

TEST(Steadiness, TheRemainingApproachIsJudgedAtItsOwnSignificance) {
  // A gap of 3.2 +- 1.7 % (what a 20.5 deg spin-up showed at t = 320): within 1 % + 3 se,
  // not within 1 % + 1 se; the drift's significance plays no part.
  cg::ApproachEstimate a;
  a.remaining = 0.032;
  a.remaining_se = 0.017;
  dem::SteadyConfig c = criterion(2e-4);
  c.max_remaining = 0.01;
  c.remaining_significance = 3.0;
  EXPECT_TRUE(cg::isCloseEnough(a, c));
  c.remaining_significance = 1.0;
  EXPECT_FALSE(cg::isCloseEnough(a, c));
  c.significance = 10.0;
  EXPECT_FALSE(cg::isCloseEnough(a, c));
  a.remaining = 0.026;
  EXPECT_TRUE(cg::isCloseEnough(a, c));
}

TEST(Steadiness, AGapJudgedAtOneStandardErrorStopsCloserToTheAsymptote) {
  // y = 10 - 3 exp(-t/150) with slow noise (sd 1 %, correlation time 15), judged as the
  // inclined spin-ups are (windows of 100 every 20, the gap over up to 4): early on the
  // gap's span is short and its se large. A stricter k never stops sooner, and at 1 se
  // the spin-ups stop with less of their approach left than at 3 se (on average 2.8 %
  // against 4.0 % for these seeds: a span shorter than tau still reads the gap short).
  double gap_at[2] = {0.0, 0.0};
  const int seeds = 8;
  for (int seed = 1; seed <= seeds; ++seed) {
    std::mt19937_64 rng(seed);
    const Series noisy = sampled([](double t) { return 10.0 - 3.0 * std::exp(-t / 150.0); }, 2000.0, 0.1, 0.1,
                                 15.0, rng);
    auto f = [&noisy](double t) { return noisy.y[static_cast<std::size_t>(std::lround(10.0 * t))]; };
    double stop[2] = {0.0, 0.0};
    for (int k = 0; k < 2; ++k) {
      dem::SteadyConfig c = criterion(2e-4);
      c.window = 100.0;
      c.check_interval = 20.0;
      c.max_remaining = 0.01;
      c.remaining_significance = k == 0 ? 3.0 : 1.0;
      cg::SpinUpMonitor monitor(c, false, 0.0);
      stop[k] = spinUp(f, monitor, 2000.0);
      ASSERT_TRUE(monitor.steady()) << "seed " << seed << ", k " << c.remaining_significance;
      gap_at[k] += 3.0 * std::exp(-stop[k] / 150.0) / (10.0 - 3.0 * std::exp(-stop[k] / 150.0)) / seeds;
    }
    EXPECT_GE(stop[1], stop[0]) << "seed " << seed;
  }
  EXPECT_LT(gap_at[1], 0.8 * gap_at[0]);
  EXPECT_LT(gap_at[1], 0.035);
}
