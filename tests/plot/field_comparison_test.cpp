// The continuum-vs-DEM helpers: bilinear resampling is exact for a bilinear field and
// wraps in x, the relative difference honours mask and zeros, row averages and their se.
#include "plot/field_comparison.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

// v_x = 1 + 2x + 3y + xy, v_y = -y on nodes x = 0..3, y = 0..2 (not periodic).
plot::GriddedVelocity bilinearField(bool periodic) {
  plot::GriddedVelocity f;
  f.grid = {0.0, 1.0, 4, 0.0, 1.0, 3, periodic};
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) {
      f.v_x.push_back(1.0 + 2.0 * i + 3.0 * j + i * j);
      f.v_y.push_back(-static_cast<double>(j));
    }
  return f;
}

TEST(FieldComparison, ResamplingReproducesABilinearFieldBetweenNodes) {
  const plot::ResampledVelocity r = resampleVelocity(bilinearField(false), {0.5, 2.25}, {0.25, 1.5});
  ASSERT_EQ(r.v_x.size(), 4u);
  // v_x(0.5, 0.25) = 1 + 1 + 0.75 + 0.125 = 2.875; v_y = -0.25; |v| = hypot(2.875, 0.25).
  EXPECT_NEAR(r.v_x[0], 2.875, 1e-12);
  EXPECT_NEAR(r.v_y[0], -0.25, 1e-12);
  EXPECT_NEAR(r.speed[0], std::hypot(2.875, 0.25), 1e-12);
  // v_x(2.25, 1.5) = 1 + 4.5 + 4.5 + 3.375 = 13.375.
  EXPECT_NEAR(r.v_x[3], 13.375, 1e-12);
}

TEST(FieldComparison, ResamplingWrapsInXAndIsUndefinedOutsideInY) {
  // Periodic, x = 3.5 is half-way between the last column (i = 3) and the first (i = 0):
  // at y = 0, v_x = (1 + 6 + 1) / 2 = 4; x = -0.5 is the same point one period left.
  const plot::ResampledVelocity r = resampleVelocity(bilinearField(true), {3.5, -0.5}, {0.0, 2.5});
  EXPECT_NEAR(r.v_x[0], 4.0, 1e-12);
  EXPECT_NEAR(r.v_x[1], 4.0, 1e-12);
  EXPECT_TRUE(std::isnan(r.speed[2]));  // y = 2.5 is above the last row (y = 2)
  // Not periodic: x = 3.5 is outside the node hull.
  EXPECT_TRUE(std::isnan(resampleVelocity(bilinearField(false), {3.5}, {0.0}).speed[0]));
}

TEST(FieldComparison, RelativeDifferenceSkipsMaskedZeroAndNaNPoints) {
  const std::vector<double> model{1.1, 2.0, 5.0, 1.0, std::nan("")};
  const std::vector<double> reference{1.0, 2.5, 1.0, 0.0, 1.0};
  const std::vector<std::int64_t> mask{1, 1, 0, 1, 1};
  const plot::RelativeDifference d = plot::relativeDifference(model, reference, mask);
  EXPECT_EQ(d.count, 2u);                            // 5.0 masked, reference 0 and NaN skipped
  EXPECT_NEAR(d.max, 0.2, 1e-12);                    // |2 - 2.5| / 2.5
  EXPECT_NEAR(d.mean, 0.5 * (0.1 + 0.2), 1e-12);     // (0.1 + 0.2) / 2
  EXPECT_NEAR(d.median, 0.15, 1e-12);                // even count: the mean of the middle two
  const plot::RelativeDifference unmasked = plot::relativeDifference(model, reference, {});
  EXPECT_NEAR(unmasked.max, 4.0, 1e-12);             // |5 - 1| / 1 unmasked
  EXPECT_NEAR(unmasked.median, 0.2, 1e-12);          // of 0.1, 0.2, 4: the middle one
  EXPECT_THROW(plot::relativeDifference({1.0}, {1.0, 2.0}, {}), std::invalid_argument);
}

TEST(FieldComparison, RowAverageMeansFiniteValuesAndCombinesTheirErrors) {
  // 2 rows x 3 columns; the second row has one NaN.
  const std::vector<double> v{1.0, 2.0, 3.0, 4.0, std::nan(""), 8.0};
  const std::vector<double> se{0.3, 0.4, 0.0, 0.6, 0.1, 0.8};
  const plot::RowProfile p = plot::rowAverage(v, se, 3, 2);
  EXPECT_NEAR(p.mean[0], 2.0, 1e-12);
  EXPECT_NEAR(p.se[0], 0.5 / 3.0, 1e-12);  // sqrt(0.09 + 0.16 + 0) / 3
  EXPECT_NEAR(p.mean[1], 6.0, 1e-12);
  EXPECT_NEAR(p.se[1], 1.0 / 2.0, 1e-12);  // sqrt(0.36 + 0.64) / 2
  EXPECT_EQ(p.count[1], 2u);
  EXPECT_TRUE(plot::rowAverage(v, {}, 3, 2).se.empty());
  EXPECT_THROW(plot::rowAverage(v, {}, 4, 2), std::invalid_argument);
}

}  // namespace

namespace {

// A model profile 10 % above a reference that is linear in y: interpolated at the
// reference heights inside the window, the relative difference is 0.1 everywhere.
TEST(ProfileDifference, InterpolatesTheModelAtTheReferenceHeightsInTheWindow) {
  const std::vector<double> y_model = {0.0, 1.0, 2.0, 3.0, 4.0};
  std::vector<double> v_model;
  for (double y : y_model) v_model.push_back(1.1 * (1.0 + y));
  const std::vector<double> y_ref = {0.25, 0.75, 1.5, 2.5, 3.5, 4.5};
  std::vector<double> v_ref;
  for (double y : y_ref) v_ref.push_back(1.0 + y);
  const plot::RelativeDifference d = plot::profileDifference(y_model, v_model, y_ref, v_ref, 0.5, 3.6);
  EXPECT_EQ(d.count, 4u);  // 0.25 lies below the window; 4.5 beyond the model
  EXPECT_NEAR(d.max, 0.1, 1e-12);
  EXPECT_NEAR(d.mean, 0.1, 1e-12);
  v_ref[2] = 2.5 * 1.1 / 1.3;  // the model 30 % above at y = 1.5
  EXPECT_NEAR(plot::profileDifference(y_model, v_model, y_ref, v_ref, 0.5, 3.6).max, 0.3, 1e-12);
  EXPECT_EQ(plot::profileDifference(y_model, v_model, y_ref, v_ref, 10.0, 11.0).count, 0u);
}

}  // namespace
