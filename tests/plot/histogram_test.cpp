// f(q): integral 1, matches a known density, honours the mask and counts the rest.
#include "plot/histogram.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(Histogram, QuantilesOfALinearDensityReproduceIt) {
  // f(q) = 2q on [0, 1]: F(q) = q^2, so q_k = sqrt((k + 1/2)/N) are its N quantiles.
  const std::size_t n = 100000;
  std::vector<double> q;
  for (std::size_t k = 0; k < n; ++k) q.push_back(std::sqrt((static_cast<double>(k) + 0.5) / static_cast<double>(n)));
  const plot::Distribution f = plot::normalisedDistribution(q, {}, {0.0, 1.0, 20});
  ASSERT_EQ(f.density.size(), 20u);
  double integral = 0.0;
  for (std::size_t b = 0; b < 20; ++b) {
    integral += f.density[b] * f.bin_width;
    // The bin average of 2q is 2 * centre exactly; quantile rounding adds at most 1/(N dq) = 2e-4.
    EXPECT_NEAR(f.density[b], 2.0 * f.bin_centres[b], 5e-4);
  }
  EXPECT_NEAR(integral, 1.0, 1e-12);
  EXPECT_EQ(f.counted, n);
}

TEST(Histogram, MaskAndRangeSelectTheValues) {
  const std::vector<double> q{0.1, 0.2, 0.3, 5.0, std::nan(""), 0.35};
  const std::vector<std::int64_t> mask{1, 1, 0, 1, 1, 1};
  const plot::Distribution f = plot::normalisedDistribution(q, mask, {0.0, 0.4, 2});
  EXPECT_EQ(f.counted, 3u);       // 0.1, 0.2, 0.35 (0.3 masked out)
  EXPECT_EQ(f.out_of_range, 1u);  // 5.0
  EXPECT_EQ(f.not_finite, 1u);    // NaN
  EXPECT_NEAR(f.density[0], 1.0 / (3 * 0.2), 1e-12);  // 0.1 in [0, 0.2): 1 of 3, width 0.2
  EXPECT_NEAR(f.density[1], 2.0 / (3 * 0.2), 1e-12);  // 0.2 and 0.35 in [0.2, 0.4)
}

TEST(Histogram, RejectsABadRangeOrMask) {
  EXPECT_THROW(plot::normalisedDistribution({1.0}, {}, {1.0, 1.0, 4}), std::invalid_argument);
  EXPECT_THROW(plot::normalisedDistribution({1.0}, {}, {0.0, 1.0, 0}), std::invalid_argument);
  EXPECT_THROW(plot::normalisedDistribution({1.0, 2.0}, {1}, {0.0, 1.0, 4}), std::invalid_argument);
}

}  // namespace
