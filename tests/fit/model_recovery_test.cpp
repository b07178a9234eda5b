// Each model recovers known parameters from noisy synthetic data, and the standard
// errors it reports match the spread of the estimates over repeated noisy trials.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fit/incline_velocity_profile.hpp"
#include "fit/saturating_law.hpp"
#include "fit/least_squares.hpp"
#include "fit/power_law.hpp"
#include "fit/solid_fraction_law.hpp"
#include "synthetic_data.hpp"

namespace {

constexpr int kTrials = 100;

struct RecoveryCase {
  std::vector<double> truth;
  std::vector<double> initial_guess;
  std::vector<double> xs;
  std::vector<int> groups;
  double relative_noise;
  std::uint64_t seed;
};

// Runs kTrials noisy fits; checks: trial 0 within 3 SE of the truth; the mean over
// trials within 3 SD/sqrt(kTrials) (no bias beyond noise); mean reported SE (scaled
// and unscaled) / empirical SD within 25 % (the SD of 100 draws is itself known to
// about 1/sqrt(2*99) = 7 %).
template <class Model>
void checkRecovery(const Model& model, const RecoveryCase& c) {
  std::mt19937_64 rng(c.seed);
  const std::size_t n = c.truth.size();
  std::vector<double> sum(n, 0.0), sum2(n, 0.0), se_sum(n, 0.0), se_unscaled_sum(n, 0.0);
  fit::FitSpec spec;
  spec.name = "recovery";
  spec.initial_guess = c.initial_guess;
  for (int trial = 0; trial < kTrials; ++trial) {
    const auto points = fit_test::noisyPoints(model, c.truth, c.xs, c.groups, c.relative_noise, rng);
    const fit::FitResult r = fit::fitWeightedLeastSquares(model, points, spec);
    ASSERT_TRUE(r.solver.usable);
    ASSERT_EQ(r.dof, static_cast<int>(c.xs.size() - n));  // dof = points - parameters
    for (std::size_t k = 0; k < n; ++k) {
      if (trial == 0) {
        EXPECT_NEAR(r.parameters[k], c.truth[k], 3.0 * r.standard_errors[k])
            << r.parameter_names[k];
      }
      sum[k] += r.parameters[k];
      sum2[k] += r.parameters[k] * r.parameters[k];
      se_sum[k] += r.standard_errors[k];
      se_unscaled_sum[k] += r.standard_errors_unscaled[k];
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double mean = sum[k] / kTrials;
    const double sd = std::sqrt((sum2[k] - kTrials * mean * mean) / (kTrials - 1));
    EXPECT_NEAR(mean, c.truth[k], 3.0 * sd / std::sqrt(kTrials)) << "parameter " << k;
    EXPECT_NEAR(se_sum[k] / kTrials / sd, 1.0, 0.25) << "scaled SE, parameter " << k;
    EXPECT_NEAR(se_unscaled_sum[k] / kTrials / sd, 1.0, 0.25) << "unscaled SE, parameter " << k;
  }
}

TEST(ModelRecovery, JopFriction) {
  // I spans 0.01..0.5 around I0 = 0.1 so that mu_s, mu_m and I0 are all determined.
  checkRecovery(fit::jopFriction(), {{0.35, 0.65, 0.1}, {0.3, 0.7, 0.2},
                                     fit_test::linspace(0.01, 0.5, 40), {}, 0.005, 11});
}

TEST(ModelRecovery, NormalStressRatioFallingAndRising) {
  // P_z/P falls and P_y'/P rises with I in the DEM (doc/DESIGN.md Sec. 10); the same form fits both,
  // here over I = 0.003..1 (k_inf is set only well above I_k = 0.03) with 0.3 % noise.
  checkRecovery(fit::normalStressRatio(), {{0.95, 0.90, 0.03}, {1.0, 0.85, 0.1},
                                           fit_test::logspace(0.003, 1.0, 40), {}, 0.003, 21});
  checkRecovery(fit::normalStressRatio(), {{1.02, 1.05, 0.03}, {1.0, 1.1, 0.1},
                                           fit_test::logspace(0.003, 1.0, 40), {}, 0.003, 22});
}

TEST(ModelRecovery, PowerLawInverseEtaHat) {
  // 1/eta_hat = m I^n with the paper's inclined values m = 2.024, n = 1.922.
  checkRecovery(fit::PowerLaw{"m", "n"}, {{2.024, 1.922}, {1.0, 1.5},
                                          fit_test::linspace(0.003, 0.15, 40), {}, 0.02, 12});
}

TEST(ModelRecovery, PowerLawFluctuationVelocity) {
  // u_bar^2 = g I^h, an exponent below 1.
  checkRecovery(fit::PowerLaw{"g", "h"}, {{1.5, 0.6}, {1.0, 1.0},
                                          fit_test::linspace(0.01, 0.15, 30), {}, 0.01, 13});
}

TEST(ModelRecovery, SolidFractionLaw) {
  // Table 1, bin I <= 0.03: phi_m = 0.644, r = 0.256, s = 0.481.
  checkRecovery(fit::SolidFractionLaw{}, {{0.644, 0.256, 0.481}, {0.65, 0.2, 0.5},
                                          fit_test::linspace(0.001, 0.03, 40), {}, 0.0005, 14});
}

TEST(ModelRecovery, InclineVelocityProfileJointOverTwoAngles) {
  fit::InclineVelocityProfile model;
  model.m = 2.024;  // fixed, the paper's inclined 1/eta_hat prefactor
  const double deg = 3.14159265358979323846 / 180.0;
  model.conditions = {{21.0 * deg, 0.59, 20.0}, {22.5 * deg, 0.58, 24.0}};
  std::vector<double> ys;
  std::vector<int> groups;
  for (int g = 0; g < 2; ++g) {
    for (double y = 0.5; y <= model.conditions[g].layer_height; y += 1.0) {
      ys.push_back(y);
      groups.push_back(g);
    }
  }
  checkRecovery(model, {{1.905}, {1.8}, ys, groups, 0.01, 15});
}

}  // namespace
