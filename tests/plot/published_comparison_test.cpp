// The verify comparison: each claim kind passes inside its tolerance and fails outside.
#include "plot/published_comparison.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(PublishedComparison, ValueWithinRelativeTolerance) {
  plot::PublishedClaim c;
  c.value = 47.03;
  c.relative_tolerance = 0.02;  // +-0.9406
  EXPECT_TRUE(plot::compareWithPublished(c, {47.9, 0.1, 0, 0}).passed);   // 47.9 - 47.03 = 0.87
  EXPECT_FALSE(plot::compareWithPublished(c, {48.0, 0.1, 0, 0}).passed);  // 0.97 > 0.9406
  EXPECT_NEAR(plot::compareWithPublished(c, {48.0, 0.1, 0, 0}).deviation, 0.97, 1e-12);
}

TEST(PublishedComparison, BoundsAndMissingValues) {
  plot::PublishedClaim upper;
  upper.kind = plot::ClaimKind::kUpperBound;
  upper.value = 0.15;  // I < 0.15
  EXPECT_TRUE(plot::compareWithPublished(upper, {0.12, 0, 0, 0}).passed);
  EXPECT_FALSE(plot::compareWithPublished(upper, {0.16, 0, 0, 0}).passed);
  plot::PublishedClaim lower;
  lower.kind = plot::ClaimKind::kLowerBound;
  lower.value = 0.0;  // N2 > 0
  EXPECT_TRUE(plot::compareWithPublished(lower, {0.01, 0, 0, 0}).passed);
  EXPECT_FALSE(plot::compareWithPublished(lower, {-0.01, 0, 0, 0}).passed);
  const plot::Verdict missing = plot::compareWithPublished(upper, {std::nan(""), 0, 0, 0});
  EXPECT_FALSE(missing.available);
  EXPECT_FALSE(missing.passed);
}

TEST(PublishedComparison, RangeComparesBothEnds) {
  plot::PublishedClaim c;
  c.kind = plot::ClaimKind::kRange;
  c.lower = 0.15;
  c.upper = 0.35;
  c.absolute_tolerance = 0.05;
  EXPECT_TRUE(plot::compareWithPublished(c, {0, 0, 0.18, 0.31}).passed);   // ends off by 0.03, 0.04
  const plot::Verdict v = plot::compareWithPublished(c, {0, 0, 0.18, 0.45});
  EXPECT_FALSE(v.passed);                                                  // upper end off by 0.10
  EXPECT_NEAR(v.deviation, 0.10, 1e-12);
  EXPECT_THROW(plot::parseClaimKind("about"), std::invalid_argument);
}

}  // namespace
