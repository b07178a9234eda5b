// The binned mean of a scatter cloud: known points give back each bin's mean and standard
// error, bins are equal in log x, and sparse or bad points are left out.
#include "plot/binned_mean.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

TEST(BinnedMean, KnownPointsGiveEachBinsMeanAndStandardError) {
  // Two decades, two bins: [0.01, 0.1) holds x = 0.01, 0.02, 0.05 with y = 1, 2, 6;
  // [0.1, 1] holds x = 0.2, 1 with y = 4, 8.
  const std::vector<double> x{0.01, 0.02, 0.05, 0.2, 1.0}, y{1.0, 2.0, 6.0, 4.0, 8.0};
  const std::vector<plot::BinnedMean> m = plot::binnedMeansLogX(x, y, 2);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].count, 3u);
  EXPECT_NEAR(m[0].x_lower, 0.01, 1e-12);
  EXPECT_NEAR(m[0].x_upper, 0.1, 1e-12);  // equal in log x: the geometric middle of [0.01, 1]
  EXPECT_NEAR(m[0].x_mean, 0.08 / 3.0, 1e-12);
  EXPECT_NEAR(m[0].y_mean, 3.0, 1e-12);
  // sample variance of {1, 2, 6}: (4 + 1 + 9)/2 = 7; se = sqrt(7/3)
  EXPECT_NEAR(m[0].y_se, std::sqrt(7.0 / 3.0), 1e-12);
  EXPECT_EQ(m[1].count, 2u);
  EXPECT_NEAR(m[1].x_upper, 1.0, 1e-12);
  EXPECT_NEAR(m[1].y_mean, 6.0, 1e-12);
  EXPECT_NEAR(m[1].y_se, 2.0, 1e-12);  // s^2 = 8, se = sqrt(8/2)
}

TEST(BinnedMean, SparseBinsAndBadPointsAreLeftOut) {
  // x <= 0, NaN and inf are not binned; the middle of three bins has one point only.
  const std::vector<double> x{1.0, 1.5, 10.0, 100.0, 90.0, -1.0, 0.0, NAN, 50.0},
      y{2.0, 4.0, 7.0, 1.0, 3.0, 5.0, 5.0, 5.0, INFINITY};
  const std::vector<plot::BinnedMean> m = plot::binnedMeansLogX(x, y, 3);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NEAR(m[0].y_mean, 3.0, 1e-12);
  EXPECT_EQ(m[1].count, 2u);
  EXPECT_NEAR(m[1].y_mean, 2.0, 1e-12);
  EXPECT_NEAR(m[1].x_lower, std::pow(10.0, 4.0 / 3.0), 1e-9);
  EXPECT_TRUE(plot::binnedMeansLogX({}, {}, 5).empty());
  // min_count 3 drops both two-point bins
  EXPECT_TRUE(plot::binnedMeansLogX(x, y, 3, 3).empty());
}

TEST(BinnedMean, EqualXGiveOneBinAndBadArgumentsThrow) {
  const std::vector<plot::BinnedMean> m = plot::binnedMeansLogX({0.5, 0.5, 0.5}, {1.0, 2.0, 3.0}, 10);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_NEAR(m[0].y_mean, 2.0, 1e-12);
  EXPECT_NEAR(m[0].y_se, 1.0 / std::sqrt(3.0), 1e-12);
  EXPECT_THROW(plot::binnedMeansLogX({1.0}, {1.0, 2.0}, 2), std::invalid_argument);
  EXPECT_THROW(plot::binnedMeansLogX({1.0}, {1.0}, 0), std::invalid_argument);
  EXPECT_THROW(plot::binnedMeansLogX({1.0}, {1.0}, 2, 1), std::invalid_argument);
}

TEST(BinnedMean, TextHasOneRowPerBin) {
  const std::string text = plot::formatBinnedMeans(plot::binnedMeansLogX({1.0, 2.0, 3.0}, {1.0, 1.0, 4.0}, 1), "I", "mu");
  EXPECT_EQ(text.rfind("# I_mean mu_mean mu_se n", 0), 0u);
  EXPECT_NE(text.find("\n2 2 1 3 1 3\n"), std::string::npos);
}

}  // namespace
