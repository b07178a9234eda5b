#include "rheology/error_propagation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

using rheology::FieldMaps;

std::size_t quantityIndex(std::string_view name) {
  for (std::size_t q = 0; q < rheology::kQuantityNames.size(); ++q) {
    if (rheology::kQuantityNames[q] == name) return q;
  }
  ADD_FAILURE() << "no quantity " << name;
  return 0;
}

// One grid point of simple shear v_x = gdot y with a given (row-major) stress.
FieldMaps simpleShearPoint(const std::vector<double>& stress) {
  FieldMaps m;
  m.ny = 1;
  m.nx = 1;
  m.velocity = {0.5, 0.0, 0.0};
  m.velocity_gradient = {0.0, 0.2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  m.solid_fraction = {0.6};
  m.stress = stress;
  m.fluctuation = {0.01, 0.0, 0.0, 0.0, 0.01, 0.0, 0.0, 0.0, 0.008};
  return m;
}

// Leave-one-out averages of per-run values: the replicas fields.h5 stores.
std::vector<std::vector<double>> leaveOneOut(const std::vector<std::vector<double>>& runs) {
  std::vector<std::vector<double>> replicas(runs.size(), std::vector<double>(runs[0].size(), 0.0));
  for (std::size_t r = 0; r < runs.size(); ++r) {
    for (std::size_t s = 0; s < runs.size(); ++s) {
      if (s == r) continue;
      for (std::size_t k = 0; k < runs[0].size(); ++k) replicas[r][k] += runs[s][k] / (runs.size() - 1.0);
    }
  }
  return replicas;
}

TEST(Jackknife, OfTheMeanEqualsTheClassicalStandardError) {
  const std::vector<double> x = {1.0, 4.0, 2.0, 7.0, 3.0};
  // mean 3.4; sum (x - 3.4)^2 = 5.76 + 0.36 + 1.96 + 12.96 + 0.16 = 21.2; SE = sqrt(21.2 / 4 / 5).
  const double classical = std::sqrt(21.2 / 4.0 / 5.0);
  std::vector<double> replicas;
  for (double xi : x) replicas.push_back((17.0 - xi) / 4.0);  // mean of the other four
  EXPECT_NEAR(rheology::jackknifeStandardError(replicas), classical, 1e-14);
}

TEST(Jackknife, NeedsTwoReplicasAndPropagatesNaN) {
  EXPECT_THROW(rheology::jackknifeStandardError({1.0}), std::invalid_argument);
  EXPECT_TRUE(std::isnan(rheology::jackknifeStandardError({1.0, std::nan("")})));
  EXPECT_DOUBLE_EQ(rheology::jackknifeStandardError({2.0, 2.0, 2.0}), 0.0);  // no scatter
}

TEST(Jackknife, StandardErrorsOfMuAndEtaMatchTheSpreadOverTrials) {
  // 20 runs; each run's stress is a fixed Newtonian-like stress plus Gaussian noise on
  // every component. Over many trials, the scatter of the ensemble estimate of mu and
  // eta is the true standard error; the jackknife SE of one trial should match it.
  const std::vector<double> stress = {10.0, -0.5, 0.0, -0.5, 10.2, 0.0, 0.0, 0.0, 9.5};
  const double noise = 0.15;
  const std::size_t runs = 20;
  const std::size_t trials = 400;
  const std::size_t mu = quantityIndex("mu");
  const std::size_t eta = quantityIndex("eta");
  std::mt19937_64 random(20240611);
  std::normal_distribution<double> gaussian(0.0, noise);
  std::vector<double> mu_estimates, eta_estimates;
  double mu_se_sum = 0.0, eta_se_sum = 0.0;
  for (std::size_t t = 0; t < trials; ++t) {
    std::vector<std::vector<double>> run_stress(runs, stress);
    std::vector<double> mean_stress(9, 0.0);
    for (auto& s : run_stress) {
      for (std::size_t k = 0; k < 9; ++k) {
        s[k] += gaussian(random);
        mean_stress[k] += s[k] / runs;
      }
    }
    std::vector<FieldMaps> replicas;
    for (const auto& s : leaveOneOut(run_stress)) replicas.push_back(simpleShearPoint(s));
    const rheology::QuantityMaps out =
        rheology::propagateJackknifeErrors(simpleShearPoint(mean_stress), replicas, rheology::MaterialConstants{});
    mu_estimates.push_back(out.mean[mu][0]);
    eta_estimates.push_back(out.mean[eta][0]);
    mu_se_sum += out.standard_error[mu][0];
    eta_se_sum += out.standard_error[eta][0];
  }
  auto spread = [](const std::vector<double>& v) {
    double m = 0.0, s = 0.0;
    for (double x : v) m += x / v.size();
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / (v.size() - 1.0));
  };
  // Linearised check of the scale: mu = |tau_xy|/P with tau_xy = 0.5, P = 9.9; the noise
  // on sigma_xy alone gives SE(mu) ~ 0.15 / sqrt(20) / 9.9 ~ 3.4e-3.
  EXPECT_NEAR(spread(mu_estimates), 0.15 / std::sqrt(20.0) / 9.9, 0.3 * 3.4e-3);
  EXPECT_NEAR(mu_se_sum / trials, spread(mu_estimates), 0.2 * spread(mu_estimates));
  EXPECT_NEAR(eta_se_sum / trials, spread(eta_estimates), 0.2 * spread(eta_estimates));
}

TEST(ErrorPropagation, MeanComesFromTheFullEnsembleFields) {
  // Replicas that disagree with the mean fields: the reported mean must still be the
  // mean fields' mu = |tau_xy|/P = 0.5/10 (and not the replica average 0.6/10).
  const std::vector<double> stress = {10.0, -0.5, 0.0, -0.5, 10.0, 0.0, 0.0, 0.0, 10.0};
  const std::vector<double> a = {10.0, -0.5, 0.0, -0.5, 10.0, 0.0, 0.0, 0.0, 10.0};
  const std::vector<double> b = {10.0, -0.7, 0.0, -0.7, 10.0, 0.0, 0.0, 0.0, 10.0};
  const rheology::QuantityMaps out = rheology::propagateJackknifeErrors(
      simpleShearPoint(stress), {simpleShearPoint(a), simpleShearPoint(b)}, rheology::MaterialConstants{});
  EXPECT_NEAR(out.mean[quantityIndex("mu")][0], 0.05, 1e-14);
  // theta = 0.05, 0.07; SE^2 = (1/2) * 2 * 0.01^2, SE = 0.01.
  EXPECT_NEAR(out.standard_error[quantityIndex("mu")][0], 0.01, 1e-14);
  // psi is the same in every replica (same gradient): SE = 0.
  EXPECT_NEAR(out.standard_error[quantityIndex("psi")][0], 0.0, 1e-14);
}

TEST(ErrorPropagation, RejectsBadShapesAndTooFewRuns) {
  const std::vector<double> stress = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  const FieldMaps good = simpleShearPoint(stress);
  EXPECT_THROW(rheology::propagateJackknifeErrors(good, {good}, rheology::MaterialConstants{}),
               std::invalid_argument);
  FieldMaps bad = good;
  bad.stress.pop_back();
  try {
    rheology::propagateJackknifeErrors(good, {good, bad}, rheology::MaterialConstants{});
    ADD_FAILURE() << "no throw for a short stress field";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("stress"), std::string::npos) << e.what();
  }
}

}  // namespace
