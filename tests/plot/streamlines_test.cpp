// Streamlines: straight in a uniform field, closed circles in a solid rotation,
// wrapped pieces in a periodic x, bilinear interpolation exact for linear fields.
#include "plot/streamlines.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "plot/flow_type_field.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

plot::GriddedVelocity linearField(std::size_t nx, std::size_t ny, double a, double b, double c, bool periodic) {
  plot::GriddedVelocity f;
  f.grid = {0.5, 1.0, nx, 0.5, 1.0, ny, periodic};
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const double x = 0.5 + static_cast<double>(i), y = 0.5 + static_cast<double>(j);
      f.v_x.push_back(a + b * x + c * y);
      f.v_y.push_back(-a + c * x - b * y);
    }
  return f;
}

TEST(Streamlines, UniformFieldGivesStraightLines) {
  const plot::GriddedVelocity field = linearField(10, 10, 1.0, 0.0, 0.0, false);  // v = (1, -1)
  plot::StreamlineSettings s;
  s.step = 0.05;
  const plot::Streamline line =
      plot::traceStreamline(plot::samplerOf(field), plot::domainOf(field.grid), {3.0, 7.0}, s);
  ASSERT_EQ(line.pieces.size(), 1u);
  const plot::Polyline& p = line.pieces.front();
  ASSERT_GT(p.size(), 10u);
  for (const plot::Point2& r : p) EXPECT_NEAR(r[0] + r[1], 10.0, 1e-12);  // on x + y = 3 + 7
  EXPECT_EQ(line.forward_stop, plot::StopReason::kEdge);
  EXPECT_EQ(line.backward_stop, plot::StopReason::kEdge);
  EXPECT_LT(p.front()[0], p.back()[0]);  // runs along the flow, +x
  // From (0.5, 9.5) to (9.5, 0.5), the node hull's corners on x + y = 10: length 9 sqrt(2), within one step.
  const double length = std::hypot(p.back()[0] - p.front()[0], p.back()[1] - p.front()[1]);
  EXPECT_GT(length, 9.0 * std::sqrt(2.0) - 2.0 * s.step);
  EXPECT_LE(length, 9.0 * std::sqrt(2.0) + 1e-12);
}

TEST(Streamlines, SolidRotationGivesClosedCirclesOfConstantRadius) {
  const plot::VelocitySampler rotation = [](const plot::Point2& r) -> std::optional<plot::Point2> {
    return plot::Point2{-r[1], r[0]};  // omega = 1 about the origin
  };
  const plot::TraceDomain domain{-2.0, 2.0, -2.0, 2.0, false};
  plot::StreamlineSettings s;
  s.step = 0.01;
  s.max_length = 20.0;
  for (double radius : {0.3, 1.0, 1.7}) {
    const plot::Streamline line = plot::traceStreamline(rotation, domain, {radius, 0.0}, s);
    EXPECT_EQ(line.forward_stop, plot::StopReason::kClosed);
    ASSERT_EQ(line.pieces.size(), 1u);
    const plot::Polyline& p = line.pieces.front();
    for (const plot::Point2& r : p) EXPECT_NEAR(std::hypot(r[0], r[1]), radius, 1e-6);
    // Closed after one turn: arc length 2 pi R, in steps of ds.
    EXPECT_NEAR(static_cast<double>(p.size() - 1) * s.step, 2.0 * kPi * radius, 1.5 * s.step);
  }
}

TEST(Streamlines, BilinearInterpolationIsExactForALinearField) {
  const plot::GriddedVelocity field = linearField(6, 5, 0.3, 0.7, -0.2, false);
  const auto v = plot::interpolateVelocity(field, {2.3, 3.9});
  ASSERT_TRUE(v.has_value());
  EXPECT_NEAR((*v)[0], 0.3 + 0.7 * 2.3 - 0.2 * 3.9, 1e-12);  // v_x = a + b x + c y
  EXPECT_NEAR((*v)[1], -0.3 - 0.2 * 2.3 - 0.7 * 3.9, 1e-12);  // v_y = -a + c x - b y
  EXPECT_FALSE(plot::interpolateVelocity(field, {0.4, 2.0}).has_value());  // left of the first node x = 0.5
  EXPECT_FALSE(plot::interpolateVelocity(field, {2.0, 4.6}).has_value());  // above the last node y = 4.5
}

TEST(Streamlines, StopsWhereTheFieldIsUndefinedOrSlow) {
  plot::GriddedVelocity field = linearField(10, 4, 1.0, 0.0, 0.0, false);
  field.v_y.assign(field.v_y.size(), 0.0);                                      // v = (1, 0)
  for (std::size_t j = 0; j < 4; ++j) field.v_x[j * 10 + 6] = std::nan("");  // column x = 6.5
  plot::StreamlineSettings s;
  s.step = 0.05;
  s.both_directions = false;
  const plot::Streamline line =
      plot::traceStreamline(plot::samplerOf(field), plot::domainOf(field.grid), {1.0, 2.0}, s);
  EXPECT_EQ(line.forward_stop, plot::StopReason::kUndefined);
  EXPECT_LT(line.pieces.front().back()[0], 6.5);  // never past the NaN column

  plot::StreamlineSettings slow = s;
  slow.min_speed = 2.0;  // |v| = 1 where defined
  const plot::Streamline none =
      plot::traceStreamline(plot::samplerOf(field), plot::domainOf(field.grid), {1.0, 2.0}, slow);
  EXPECT_EQ(none.forward_stop, plot::StopReason::kSlow);
  EXPECT_TRUE(none.pieces.empty());
}

TEST(Streamlines, PeriodicXWrapsIntoPiecesInsideOnePeriod) {
  plot::GriddedVelocity field;
  field.grid = {0.5, 1.0, 8, 0.5, 1.0, 3, true};  // period 8 in x
  field.v_x.assign(24, 1.0);
  field.v_y.assign(24, 0.0);
  plot::StreamlineSettings s;
  s.step = 0.1;
  s.max_length = 20.0;
  s.both_directions = false;
  const plot::Streamline line =
      plot::traceStreamline(plot::samplerOf(field), plot::domainOf(field.grid), {1.0, 1.5}, s);
  // 20 along x from x = 1 crosses x = 8.5 (the wrap, domain [0.5, 8.5)) at 7.5 and 15.5: three pieces.
  ASSERT_EQ(line.pieces.size(), 3u);
  for (const plot::Polyline& p : line.pieces)
    for (const plot::Point2& r : p) {
      EXPECT_GE(r[0], 0.5);
      EXPECT_LT(r[0], 8.5);
      EXPECT_NEAR(r[1], 1.5, 1e-12);
    }
  EXPECT_EQ(line.forward_stop, plot::StopReason::kMaxLength);
}

TEST(Streamlines, FormatSeparatesPiecesByBlankLines) {
  plot::Streamline a;
  a.pieces = {{{0, 0}, {1, 1}}, {{2, 2}, {3, 3}}};
  const std::string text = plot::formatStreamlines({a});
  EXPECT_EQ(text, "# x y  (one block per streamline piece)\n0 0\n1 1\n\n2 2\n3 3\n\n");
}

TEST(FlowType, StreamlinesFollowTheLevelSetsOfYSquaredMinusPsiXSquared) {
  plot::FlowTypeView view;
  for (double psi : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
    const std::vector<plot::Streamline> lines = plot::flowTypeStreamlines(psi, view);
    ASSERT_FALSE(lines.empty());
    for (const plot::Streamline& line : lines)
      for (const plot::Polyline& p : line.pieces) {
        // d/dt (y^2 - psi x^2) = 2 y psi x - 2 psi x y = 0 along v = (y, psi x).
        const double level = p.front()[1] * p.front()[1] - psi * p.front()[0] * p.front()[0];
        for (const plot::Point2& r : p) EXPECT_NEAR(r[1] * r[1] - psi * r[0] * r[0], level, 1e-6) << "psi " << psi;
      }
  }
  EXPECT_THROW(plot::flowTypeStreamlines(1.5, view), std::invalid_argument);
}

}  // namespace
