// Richardson's estimate of the discharge as dx -> 0 from the grid rows of the sensitivity
// table, on discharges made from a known limit: Q(h) = Q_0 + c h^p.
#include <gtest/gtest.h>

#include <cmath>

#include "continuum/sensitivity.hpp"

namespace continuum {
namespace {

constexpr double kLimit = 100.0;  // Q_0

// The reference at h_ref, then a "grid_spacing" row per h, and a base row that must not count.
void table(double h_ref, const std::vector<double>& spacings, double c, double p,
           std::vector<SensitivityVariant>* variants, std::vector<SensitivityRow>* rows) {
  auto add = [&](const std::string& parameter, double h) {
    SensitivityVariant v{parameter, std::to_string(h), BinFlowSettings{}};
    v.settings.grid_spacing = h;
    variants->push_back(v);
    rows->push_back(SensitivityRow{parameter, v.value, kLimit + c * std::pow(h, p), 0.0, 10, true, 0.0, ""});
  };
  add("reference", h_ref);
  for (double h : spacings) add("grid_spacing", h);
  add("base", h_ref);
  rows->back().mass_flow_rate = 1e6;  // a base row's discharge is no grid's
}

TEST(GridLimit, ThreeGridsGiveTheOrderAndTheLimit) {
  std::vector<SensitivityVariant> v;
  std::vector<SensitivityRow> rows;
  table(0.5, {1.0, 0.25}, 8.0, 1.5, &v, &rows);  // Q = 100 + 8 h^1.5 on h = 1, 0.5, 0.25
  const std::vector<SensitivityRow> limit = gridLimitRows(v, rows);
  ASSERT_EQ(limit.size(), 1u);
  EXPECT_EQ(limit[0].parameter, "grid_limit");
  EXPECT_EQ(limit[0].value, "Richardson, observed p = 1.5");
  EXPECT_NEAR(limit[0].mass_flow_rate, kLimit, 1e-9);
  // against the reference Q(0.5) = 100 + 8 / 2^1.5
  EXPECT_NEAR(limit[0].relative_change, kLimit / (kLimit + 8.0 / std::pow(2.0, 1.5)) - 1.0, 1e-12);
}

TEST(GridLimit, TwoGridsBracketTheLimitOfOrderOneToTwo) {
  for (const double p : {1.0, 1.4, 2.0}) {
    std::vector<SensitivityVariant> v;
    std::vector<SensitivityRow> rows;
    table(0.5, {1.0}, -6.0, p, &v, &rows);  // from below: Q = 100 - 6 h^p
    const std::vector<SensitivityRow> limit = gridLimitRows(v, rows);
    ASSERT_EQ(limit.size(), 2u);
    EXPECT_EQ(limit[0].value, "Richardson p = 1");
    EXPECT_EQ(limit[1].value, "Richardson p = 2");
    const double lo = std::min(limit[0].mass_flow_rate, limit[1].mass_flow_rate);
    const double hi = std::max(limit[0].mass_flow_rate, limit[1].mass_flow_rate);
    EXPECT_LE(lo, kLimit + 1e-9) << "p = " << p;
    EXPECT_GE(hi, kLimit - 1e-9) << "p = " << p;
  }
}

TEST(GridLimit, AnUnconvergedOrNonMonotoneGridGivesNoLimit) {
  std::vector<SensitivityVariant> v;
  std::vector<SensitivityRow> rows;
  table(0.5, {1.0}, 8.0, 1.0, &v, &rows);
  rows[1].converged = false;  // the h = 1 solve: one grid left
  EXPECT_TRUE(gridLimitRows(v, rows).empty());

  v.clear();
  rows.clear();
  table(0.5, {1.0, 0.25}, 8.0, 1.0, &v, &rows);
  rows[2].mass_flow_rate = rows[0].mass_flow_rate + 1.0;  // h = 0.25 moves away again
  const std::vector<SensitivityRow> limit = gridLimitRows(v, rows);
  ASSERT_EQ(limit.size(), 1u);
  EXPECT_EQ(limit[0].value, "not monotone");
  EXPECT_TRUE(std::isnan(limit[0].mass_flow_rate));
  EXPECT_FALSE(limit[0].converged);
}

}  // namespace
}  // namespace continuum
