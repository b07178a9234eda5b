// A case's steadiness from its members together (cg/ensemble_steadiness.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include "cg/ensemble_steadiness.hpp"
#include "cg/steadiness.hpp"

namespace {

dem::SteadyConfig criterion(double max_rate) {
  dem::SteadyConfig c;
  c.max_drift_rate = max_rate;
  c.significance = 3.0;
  return c;
}

std::vector<std::vector<cg::MemberSeriesDrift>> membersWithRates(const std::vector<double>& rates) {
  std::vector<std::vector<cg::MemberSeriesDrift>> members;
  for (double r : rates) members.push_back({{"kinetic_energy", r}});
  return members;
}

// `members` windows of a series 10 (1 + rate t) + AR(1) noise (sigma, tau), recorded
// every 0.1 over [0, 15], each member's drift measured on its own window.
std::vector<cg::DriftEstimate> memberDrifts(int members, double rate, double sigma, double tau, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  const double dt = 0.1, rho = std::exp(-dt / tau);
  std::vector<cg::DriftEstimate> out;
  for (int m = 0; m < members; ++m) {
    std::vector<double> t, y;
    double e = sigma * normal(rng);
    for (int k = 0; k <= 150; ++k) {
      t.push_back(k * dt);
      y.push_back(10.0 * (1.0 + rate * t.back()) + e);
      e = rho * e + sigma * std::sqrt(1.0 - rho * rho) * normal(rng);
    }
    out.push_back(cg::measureDrift(t, y, 0.0, 15.0));
  }
  return out;
}

std::vector<std::vector<cg::MemberSeriesDrift>> asMembers(const std::vector<cg::DriftEstimate>& drifts) {
  std::vector<std::vector<cg::MemberSeriesDrift>> members;
  for (const cg::DriftEstimate& d : drifts) members.push_back({{"kinetic_energy", d.rate}});
  return members;
}

}  // namespace

TEST(EnsembleSteadiness, TheMeanRateAndTheStandardErrorOfTheMembersScatter) {
  // rates 1, 2, 3, 4 (x 1e-3): mean 2.5e-3, sd sqrt(5/3) e-3, se = sd / 2
  const cg::EnsembleVerdict v = cg::assessEnsembleSteadiness(membersWithRates({1e-3, 2e-3, 3e-3, 4e-3}), criterion(0.0));
  ASSERT_EQ(v.series.size(), 1u);
  EXPECT_EQ(v.series[0].members, 4u);
  EXPECT_NEAR(v.series[0].mean_rate, 2.5e-3, 1e-15);
  EXPECT_NEAR(v.series[0].standard_error, std::sqrt(5.0 / 3.0) * 1e-3 / 2.0, 1e-15);
  EXPECT_FALSE(v.steady);  // 2.5e-3 > 0 + 3 x 0.645e-3
  EXPECT_TRUE(cg::assessEnsembleSteadiness(membersWithRates({1e-3, 2e-3, 3e-3, 4e-3}), criterion(1e-3)).steady);
}

TEST(EnsembleSteadiness, ACommonDriftBeyondTheLimitAndItsScatterIsNotSteady) {
  const cg::EnsembleVerdict v =
      cg::assessEnsembleSteadiness(membersWithRates({5.0e-3, 5.2e-3, 4.9e-3, 5.1e-3, 4.8e-3}), criterion(2e-4));
  EXPECT_FALSE(v.steady);
  EXPECT_TRUE(v.series[0].undetermined.empty());
  // the same drift within the limit is steady
  EXPECT_TRUE(cg::assessEnsembleSteadiness(membersWithRates({5.0e-3, 5.2e-3, 4.9e-3}), criterion(6e-3)).steady);
}

TEST(EnsembleSteadiness, TooFewOrIncompleteMembersLeaveTheSeriesUndetermined) {
  const cg::EnsembleVerdict one = cg::assessEnsembleSteadiness(membersWithRates({0.0}), criterion(1.0));
  EXPECT_FALSE(one.steady);
  EXPECT_NE(one.series[0].undetermined.find("need >= 2"), std::string::npos);
  std::vector<std::vector<cg::MemberSeriesDrift>> members = membersWithRates({0.0, 0.0, 0.0});
  members[1].push_back({"discharge_rate", 0.0});  // only one member measured the discharge
  members[2][0].rate = std::nan("");               // and one could not measure its kinetic energy
  const cg::EnsembleVerdict v = cg::assessEnsembleSteadiness(members, criterion(1.0));
  ASSERT_EQ(v.series.size(), 2u);
  EXPECT_FALSE(v.steady);
  EXPECT_NE(v.series[0].undetermined.find("member 2"), std::string::npos);
  EXPECT_NE(v.series[1].undetermined.find("member 0"), std::string::npos);
  EXPECT_FALSE(cg::assessEnsembleSteadiness({{}, {}}, criterion(1.0)).steady);  // nothing judged
}

// Why the members are judged together: on windows of 3 correlation times, ten members
// judged one by one at 3 standard errors flag most stationary cases, the ensemble few;
// and the ensemble still sees a drift of 6 % over a window.
TEST(EnsembleSteadiness, FewFalseAlarmsOnShortWindowsWhereMembersOneByOneGiveMany) {
  std::mt19937_64 rng(20);
  const dem::SteadyConfig c = criterion(2e-4);
  const int cases = 200;
  int ensemble_flags = 0, member_flags = 0, drifts_seen = 0;
  for (int k = 0; k < cases; ++k) {
    const std::vector<cg::DriftEstimate> stationary = memberDrifts(10, 0.0, 0.1, 5.0, rng);
    ensemble_flags += cg::assessEnsembleSteadiness(asMembers(stationary), c).steady ? 0 : 1;
    member_flags += std::any_of(stationary.begin(), stationary.end(),
                                [&](const cg::DriftEstimate& d) { return !cg::isSteady(d, c); });
    drifts_seen += cg::assessEnsembleSteadiness(asMembers(memberDrifts(10, 4e-3, 0.1, 5.0, rng)), c).steady ? 0 : 1;
  }
  std::cout << "flagged of " << cases << " stationary cases: ensemble " << ensemble_flags << ", members one by one "
            << member_flags << "; drifting cases seen " << drifts_seen << "\n";
  EXPECT_LT(ensemble_flags, cases / 20);
  EXPECT_GT(member_flags, cases / 2);
  EXPECT_GT(drifts_seen, cases * 9 / 10);
}
