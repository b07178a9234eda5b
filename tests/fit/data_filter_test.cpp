#include "fit/data_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

TEST(DataFilter, CountsEachExclusionUnderItsFirstReason) {
  fit::PointFilter filter;
  filter.x_greater_than = 0.02;  // the paper's bin Jop range I > 0.02
  filter.x_at_most = 0.1;
  filter.max_relative_se = 0.02;  // se/|mean| < 2 %
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<fit::DataPoint> points = {
      {0.05, 0.40, 0.001, 0},  // kept: 0.001/0.40 = 0.25 %
      {0.08, 0.50, 0.009, 1},  // kept: 1.8 %
      {0.02, 0.30, 0.001, 0},  // below: I > 0.02 is exclusive
      {0.01, 0.30, 0.100, 0},  // below (first reason), though its se is also too large
      {0.10, 0.55, 0.001, 0},  // kept: x_at_most is inclusive
      {0.12, 0.60, 0.001, 0},  // above
      {0.05, 0.40, 0.008, 0},  // se too large: 0.008/0.40 = 2 % is not < 2 %
      {0.05, -0.40, 0.010, 0}, // se too large: 0.010/|-0.40| = 2.5 %
      {nan, 0.40, 0.001, 0},   // invalid
      {0.05, 0.40, 0.0, 0},    // invalid: se = 0 would give infinite weight
  };
  const fit::FilteredPoints out = fit::applyFilter(points, filter);
  EXPECT_EQ(out.report.n_input, 10u);
  EXPECT_EQ(out.report.n_kept, 3u);
  EXPECT_EQ(out.report.n_below_range, 2u);
  EXPECT_EQ(out.report.n_above_range, 1u);
  EXPECT_EQ(out.report.n_se_too_large, 2u);
  EXPECT_EQ(out.report.n_invalid, 2u);
  EXPECT_EQ(out.report.excluded(), 7u);  // 10 - 3
  ASSERT_EQ(out.kept.size(), 3u);
  EXPECT_EQ(out.kept[1].group, 1);  // kept points keep their case
  EXPECT_DOUBLE_EQ(out.kept[2].x, 0.10);
  EXPECT_EQ(fit::summarize(out.report),
            "kept 3 of 10 (2 invalid, 2 below range, 1 above range, 2 se too large)");
}

TEST(DataFilter, DefaultFilterKeepsEveryValidPoint) {
  const fit::FilteredPoints out =
      fit::applyFilter({{1e-6, 1.0, 5.0, 0}, {1e6, -3.0, 1.0, 0}}, fit::PointFilter{});
  EXPECT_EQ(out.report.n_kept, 2u);  // no range, no se limit
}

TEST(DataFilter, DescribesRangeAndSeLimit) {
  fit::PointFilter filter;
  filter.x_greater_than = 0.03;
  filter.max_relative_se = 0.05;
  EXPECT_EQ(fit::describe(filter, "I", "1/eta_hat"), "I > 0.03, se/|1/eta_hat| < 0.05");
  filter.x_greater_than = -std::numeric_limits<double>::infinity();
  filter.x_at_most = 0.03;
  EXPECT_EQ(fit::describe(filter, "I", "phi"), "I <= 0.03, se/|phi| < 0.05");
}

TEST(DataFilter, RejectsUnusableSettings) {
  fit::PointFilter empty_range;
  empty_range.x_greater_than = 0.1;
  empty_range.x_at_most = 0.05;
  EXPECT_THROW(fit::validate(empty_range, "phi_high_I"), std::invalid_argument);
  fit::PointFilter zero_se;
  zero_se.max_relative_se = 0.0;
  EXPECT_THROW(fit::validate(zero_se, "jop"), std::invalid_argument);
}

}  // namespace
