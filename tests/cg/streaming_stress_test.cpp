// Maxwellian velocities of temperature T (each component normal with variance
// T/m): the streaming stress is sigma_s = n m <C C> = n T I, and the ensemble's
// jackknife standard error matches the spread of repeated independent trials.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cg/ensemble.hpp"
#include "cg/fields.hpp"
#include "cg/height_histogram.hpp"
#include "cg/moments.hpp"
#include "particle_batch.hpp"

namespace {

// `per_box` particles uniformly in each box, velocities drift + N(0, T/m).
void addMaxwellianSample(const cg::BoxGrid& grid, int per_box, double mass, double T,
                         std::mt19937_64& rng, cg::MomentAccumulator& acc) {
  std::uniform_real_distribution<double> offset(-0.5, 0.5);
  std::normal_distribution<double> thermal(0.0, std::sqrt(T / mass));
  cg_test::ParticleBatch batch;
  for (std::size_t iz = 0; iz < grid.z().count; ++iz)
    for (std::size_t iy = 0; iy < grid.y().count; ++iy)
      for (std::size_t ix = 0; ix < grid.x().count; ++ix)
        for (int p = 0; p < per_box; ++p)
          batch.add(grid.x().centre(ix) + offset(rng), grid.y().centre(iy) + offset(rng),
                    grid.z().centre(iz) + offset(rng), 0.5 + thermal(rng), -1.0 + thermal(rng),
                    thermal(rng), 0.5, mass);
  batch.addTo(acc);
  acc.endSample();
}

}  // namespace

TEST(StreamingStress, MaxwellianGivesNTIdentity) {
  const cg::BoxGrid grid({0.0, 3, 1.0, 1.0, true}, {0.0, 3, 1.0, 1.0, false},
                         {0.0, 2, 1.0, 1.0, true});
  const int per_box = 2000, samples = 5;
  const double mass = 2.0, T = 0.3;
  std::mt19937_64 rng(7);
  cg::MomentAccumulator acc(grid);
  for (int s = 0; s < samples; ++s) addMaxwellianSample(grid, per_box, mass, T, rng, acc);
  const cg::Fields f = cg::computeFields(grid, acc.sums(), samples);
  const double n = per_box;           // per_box particles in a unit box
  const double expected = n * T;      // n m (T/m)
  const double draws = per_box * samples;
  // Relative sd of a variance estimate is sqrt(2/draws), of a covariance sqrt(1/draws).
  const double tol_diag = 5.0 * expected * std::sqrt(2.0 / draws);
  const double tol_off = 5.0 * expected * std::sqrt(1.0 / draws);
  for (std::size_t b = 0; b < grid.boxCount(); ++b)
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) {
        const double s = f.stress_streaming[9 * b + 3 * i + k];
        if (i == k) {
          EXPECT_NEAR(s, expected, tol_diag);
        } else {
          EXPECT_NEAR(s, 0.0, tol_off);
        }
      }
}

TEST(StreamingStress, JackknifeErrorMatchesTheSpreadOfIndependentTrials) {
  const cg::BoxGrid grid({0.0, 1, 1.0, 1.0, false}, {0.0, 1, 1.0, 1.0, false},
                         {0.0, 1, 1.0, 1.0, false});
  const int trials = 200, runs = 8, per_box = 40;
  const double mass = 1.0, T = 0.5;
  std::mt19937_64 rng(11);
  double sum_mean = 0.0, sum_mean2 = 0.0, sum_se2 = 0.0;
  for (int t = 0; t < trials; ++t) {
    cg::EnsembleBuilder builder(grid);
    for (int r = 0; r < runs; ++r) {
      cg::MomentAccumulator acc(grid);
      addMaxwellianSample(grid, per_box, mass, T, rng, acc);
      cg::HeightHistogram profile(0.0, 1.0, 0.5);
      cg::RunSums run{acc.sums(), 1.0, profile.edges(), profile.counts(), 1.0, 1.0};
      builder.addRun(run);
    }
    const cg::CaseFields merged = builder.finish();
    for (const cg::EnsembleField& field : merged.fields)
      if (field.name == "stress_streaming") {
        sum_mean += field.mean[0];  // xx component of the one box
        sum_mean2 += field.mean[0] * field.mean[0];
        sum_se2 += field.standard_error[0] * field.standard_error[0];
      }
  }
  const double mean = sum_mean / trials;
  const double spread = std::sqrt((sum_mean2 / trials - mean * mean) * trials / (trials - 1.0));
  const double rms_se = std::sqrt(sum_se2 / trials);
  ASSERT_GT(spread, 0.0);
  // Both estimate sd(mean of 8 runs) = n T sqrt(2/(8 x 40)) ~ 1.6 here.
  EXPECT_NEAR(rms_se / spread, 1.0, 0.2);
  EXPECT_NEAR(mean, per_box * T, 5.0 * spread / std::sqrt(trials));  // unbiased: n T
}
