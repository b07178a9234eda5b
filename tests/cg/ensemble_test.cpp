// Equal weight per run and the jackknife standard error across runs (doc/DESIGN.md Sec. 4).
#include <gtest/gtest.h>

#include <cmath>

#include "cg/ensemble.hpp"
#include "cg/height_histogram.hpp"
#include "cg/moments.hpp"

namespace {

cg::BoxGrid twoByTwoGrid() {
  return cg::BoxGrid({0.0, 2, 1.0, 1.0, true}, {0.0, 1, 1.0, 1.0, false},
                     {0.0, 2, 1.0, 1.0, true});
}

// A run of S samples whose every box holds `count_per_sample` particles of
// volume `volume` at rest in each sample.
cg::RunSums constantRun(double count_per_sample, double volume, double samples,
                        double mass_rate, const std::vector<double>& profile_counts) {
  const cg::BoxGrid grid = twoByTwoGrid();
  cg::RunSums run;
  run.moments.assign(grid.boxCount() * cg::moment::kPerBox, 0.0);
  for (std::size_t b = 0; b < grid.boxCount(); ++b) {
    run.moments[b * cg::moment::kPerBox + cg::moment::kCount] = count_per_sample * samples;
    run.moments[b * cg::moment::kPerBox + cg::moment::kVolume] =
        volume * count_per_sample * samples;
  }
  run.samples = samples;
  run.profile_edges = {0.0, 0.5, 1.0};
  run.profile_counts = profile_counts;
  run.mass_rate = mass_rate;
  run.free_surface = 30.0 + mass_rate;
  return run;
}

const cg::EnsembleField& field(const cg::CaseFields& merged, const std::string& name) {
  for (const auto& f : merged.fields)
    if (f.name == name) return f;
  throw std::runtime_error("no field " + name);
}

}  // namespace

TEST(Ensemble, StandardErrorOfConstantPlusKnownNoiseIsAnalytic) {
  // Run r: density n0 + e_r, e = {-3, -1, 1, 3} x 0.01 (per box of volume 1 x 2 in z).
  const double n0 = 0.8, e[4] = {-0.03, -0.01, 0.01, 0.03};
  cg::EnsembleBuilder builder(twoByTwoGrid());
  for (int r = 0; r < 4; ++r)
    builder.addRun(constantRun(n0 + e[r], 0.5, 1.0 + r, 47.0 + 100.0 * e[r],
                               {2.0 * (1.0 + r) * (1.0 + e[r]), 0.0}));
  const cg::CaseFields merged = builder.finish();
  // s^2 = (9 + 1 + 1 + 9) 1e-4 / 3, SE = s / sqrt(4) = sqrt(20/12) x 0.01.
  const double se = std::sqrt(20.0 / 12.0) * 0.01;
  const auto& n = field(merged, "number_density");
  ASSERT_EQ(n.shape, (std::vector<std::size_t>{1, 2}));  // [n_y, n_x]
  ASSERT_EQ(n.replicas.size(), 4u * 2u);                 // [R, n_y, n_x]
  for (std::size_t b = 0; b < 2; ++b) {
    EXPECT_NEAR(n.mean[b], n0, 1e-14);  // mean of e is 0
    EXPECT_NEAR(n.standard_error[b], se, 1e-14);
  }
  const auto& phi = field(merged, "phi");
  EXPECT_NEAR(phi.mean[0], 0.5 * n0, 1e-14);         // phi = n V_j
  EXPECT_NEAR(phi.standard_error[0], 0.5 * se, 1e-14);
  // Mass rate 47 + 100 e_r: mean 47, SE 100 x se.
  EXPECT_NEAR(merged.mass_rate.mean[0], 47.0, 1e-12);
  EXPECT_NEAR(merged.mass_rate.standard_error[0], 100.0 * se, 1e-12);
  EXPECT_EQ(merged.mass_rate_runs.size(), 4u);
  EXPECT_NEAR(merged.free_surface_mean, 77.0, 1e-12);  // 30 + mean mass rate
  // Profile: counts 2 S (1 + e_r) in a bin of dy = 0.5 over area 2 x 2:
  // n(y) = 2 (1 + e_r) / (0.5 x 4) = 1 + e_r, so mean 1 and SE se.
  ASSERT_EQ(merged.profile_y.size(), 2u);
  EXPECT_DOUBLE_EQ(merged.profile_y[0], 0.25);
  EXPECT_NEAR(merged.number_density_profile.mean[0], 1.0, 1e-14);
  EXPECT_NEAR(merged.number_density_profile.standard_error[0], se, 1e-14);
}

TEST(Ensemble, RunsGetEqualWeightWhateverTheirSampleCount) {
  cg::EnsembleBuilder builder(twoByTwoGrid());
  builder.addRun(constantRun(1.0, 0.5, 1.0, 1.0, {0.0, 0.0}));   // 1 sample of density 1
  builder.addRun(constantRun(3.0, 0.5, 9.0, 1.0, {0.0, 0.0}));   // 9 samples of density 3
  const cg::CaseFields merged = builder.finish();
  // Equal weight: (1 + 3)/2 = 2 (pooling all samples would give (1 + 27)/10 = 2.8).
  EXPECT_NEAR(field(merged, "number_density").mean[0], 2.0, 1e-14);
  EXPECT_NEAR(merged.fields3d.number_density[0], 2.0, 1e-14);  // 3D mean, same rule
}

TEST(Ensemble, RefusesFewerThanTwoRunsAndMismatchedRuns) {
  cg::EnsembleBuilder builder(twoByTwoGrid());
  builder.addRun(constantRun(1.0, 0.5, 1.0, 1.0, {0.0, 0.0}));
  EXPECT_THROW(builder.finish(), std::invalid_argument);  // one run has no spread
  cg::RunSums wrong = constantRun(1.0, 0.5, 1.0, 1.0, {0.0, 0.0});
  wrong.moments.pop_back();
  EXPECT_THROW(builder.addRun(wrong), std::invalid_argument);
  cg::RunSums other_profile = constantRun(1.0, 0.5, 1.0, 1.0, {0.0, 0.0});
  other_profile.profile_edges = {0.0, 0.4, 1.0};
  EXPECT_THROW(builder.addRun(other_profile), std::invalid_argument);
  cg::RunSums no_samples = constantRun(1.0, 0.5, 1.0, 1.0, {0.0, 0.0});
  no_samples.samples = 0.0;
  EXPECT_THROW(builder.addRun(no_samples), std::invalid_argument);
}

TEST(Ensemble, JackknifeOfScalarsMatchesTheSampleFormula) {
  // x = {1, 2, 6}: mean 3, s^2 = (4 + 1 + 9)/2 = 7, SE = sqrt(7/3).
  const cg::MeanAndError m = cg::meanAndJackknifeError({1.0, 2.0, 6.0});
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_NEAR(m.standard_error, std::sqrt(7.0 / 3.0), 1e-14);
}

TEST(Ensemble, WindowAverageUsesOnlyTheWindow) {
  // Samples at t = 0..4 with value 10 t; window [1.5, 3.5] keeps t = 2, 3: mean 25.
  EXPECT_DOUBLE_EQ(cg::windowAverage({0, 1, 2, 3, 4}, {0, 10, 20, 30, 40}, 1.5, 3.5), 25.0);
  EXPECT_THROW(cg::windowAverage({0, 1}, {0, 1}, 5.0, 6.0), std::invalid_argument);
}

TEST(HeightHistogram, BinsHeightsAndGivesNumberDensity) {
  cg::HeightHistogram h(0.0, 1.0, 0.25);
  const double y[] = {0.1, 0.2, 0.3, 0.99, 1.0, -0.1};  // 1.0 and -0.1 are outside [0, 1)
  h.addHeights(6, y);
  h.endSample();
  ASSERT_EQ(h.counts().size(), 4u);  // 1 / 0.25
  EXPECT_EQ(h.counts(), (std::vector<double>{2, 1, 0, 1}));
  // n = counts / (S dy A) with A = 2: bin 0 -> 2 / (1 x 0.25 x 2) = 4.
  const auto n = cg::numberDensityProfile(h.edges(), h.counts(), 1.0, 2.0);
  EXPECT_DOUBLE_EQ(n[0], 4.0);
  EXPECT_THROW(cg::HeightHistogram(1.0, 0.0, 0.1), std::invalid_argument);  // y_hi below y_lo
}
