// Velocity Verlet's vectorised per-sphere updates (dem/verlet.hpp): exact for a
// constant acceleration, masked spheres stay put and stay out of the drift's summary.
#include <gtest/gtest.h>

#include <vector>

#include "dem/verlet.hpp"

using namespace dem;

namespace {

// n spheres in arrays of their own, at rest at the origin; (v, w) and (f, T) as lines
// of eight lanes (dem/lanes8.hpp).
struct Spheres {
  explicit Spheres(std::size_t n)
      : centre(n), motion(n), load(n), inv_mass(n, 1.0), inv_inertia(n, 1.0), mobile(n, 1.0) {}
  VerletArrays arrays() {
    return VerletArrays{centre.data(), motion.data(), load.data(), inv_mass.data(), inv_inertia.data(), mobile.data()};
  }
  double x(std::size_t i) const { return centre[i].x; }
  double y(std::size_t i) const { return centre[i].y; }
  double vx(std::size_t i) const { return motion[i].v[0]; }
  double vy(std::size_t i) const { return motion[i].v[1]; }
  double wz(std::size_t i) const { return motion[i].v[6]; }
  std::vector<Centre> centre;
  std::vector<Lanes8> motion, load;
  std::vector<double> inv_mass, inv_inertia, mobile;
};

}  // namespace

// Under a constant acceleration a = f/m + g velocity Verlet is exact:
// y(t) = v0 t + a t^2 / 2, v(t) = v0 + a t, and w(t) = T t / I.
TEST(Verlet, ConstantAccelerationIsIntegratedExactly) {
  const std::size_t n = 13;  // not a multiple of the vector width: the loops' remainders count too
  Spheres s(n);
  const VerletConstants c{1e-3, {0.0, -1.0, 0.0}};
  for (std::size_t i = 0; i < n; ++i) {
    s.inv_mass[i] = 1.0 / (1.0 + i);
    s.motion[i].v[0] = 0.1 * i;
  }
  const double fy = 0.5, torque = 2.0;
  const int steps = 1000;
  for (int k = 0; k < steps; ++k) {
    // the force pass would add the pair forces here: a constant force and torque
    for (std::size_t i = 0; i < n; ++i) {
      s.load[i].v[1] = fy;
      s.load[i].v[6] = torque;
    }
    halfKicks(s.arrays(), c, 0, n);  // second half kick of step k
    if (k + 1 == steps) break;
    // the first half kick of step k+1 needs the same forces again: the force pass
    // spends them, so put them back
    for (std::size_t i = 0; i < n; ++i) {
      s.load[i].v[1] = fy;
      s.load[i].v[6] = torque;
    }
    kickAndDrift(s.arrays(), c, 1, 0, n, Vec3{});
    if (k == 0) {
      for (int k = 0; k < 8; ++k) EXPECT_EQ(s.load[0].v[k], 0.0) << "the forces are spent after the drift";
    }
  }
  // 2 steps - 1 half kicks and steps - 1 drifts; drift k (from 0) moves with
  // v = (k + 1) a dt, so y = a dt^2 (steps - 1) steps / 2.
  for (std::size_t i = 0; i < n; ++i) {
    const double a = fy * s.inv_mass[i] - 1.0;
    EXPECT_NEAR(s.vy(i), a * (2 * steps - 1) * 0.5 * c.dt, 1e-12);
    EXPECT_NEAR(s.vx(i), 0.1 * i, 1e-15);
    EXPECT_NEAR(s.x(i), 0.1 * i * (steps - 1) * c.dt, 1e-12);
    EXPECT_NEAR(s.y(i), a * c.dt * c.dt * (steps - 1) * steps / 2.0, 1e-12);
    EXPECT_NEAR(s.wz(i), torque * (2 * steps - 1) * 0.5 * c.dt, 1e-12);
    EXPECT_EQ(s.motion[i].v[3], 0.0) << "the padding lanes stay 0";
    EXPECT_EQ(s.motion[i].v[7], 0.0);
  }
}

// Fixed (1/m = 0) and parked (at rest, far below) spheres are masked: gravity does not
// move them and the summary sees only the mobile ones.
TEST(Verlet, MaskedSpheresStayPutAndOutOfTheSummary) {
  Spheres s(3);
  const VerletConstants c{1e-2, {0.0, -1.0, 0.0}};
  s.inv_mass[0] = s.inv_inertia[0] = 0.0;  // fixed
  s.mobile[0] = 0.0;
  s.centre[1].y = -1e6;  // parked: masked
  s.mobile[1] = 0.0;
  s.centre[2].y = 3.0;  // mobile, falls
  s.motion[2].v[0] = 2.0;
  DriftResult r;
  for (int k = 0; k < 49; ++k) r = kickAndDrift(s.arrays(), c, 2, 0, 3, Vec3{});
  // the same drift measured in a frame moving with (2, -0.5, 1): the speed relative to it
  Spheres t = s;
  const DriftResult moving = kickAndDrift(t.arrays(), c, 2, 0, 3, Vec3{2.0, -0.5, 1.0});
  r = kickAndDrift(s.arrays(), c, 2, 0, 3, Vec3{});
  EXPECT_EQ(t.y(2), s.y(2)) << "the frame changes no motion";
  EXPECT_DOUBLE_EQ(moving.max_speed_sq, 1.0) << "(2, -0.5, 0) - (2, -0.5, 1)";
  EXPECT_EQ(s.y(0), 0.0);
  EXPECT_EQ(s.vy(0), 0.0);
  EXPECT_EQ(s.y(1), -1e6);
  EXPECT_EQ(s.vy(1), 0.0);
  EXPECT_LT(s.y(2), 3.0);
  EXPECT_DOUBLE_EQ(r.lowest_y, s.y(2)) << "the lowest mobile centre, not the parked one";
  // the speed the last drift moved with: v_y after 100 half kicks of g dt/2
  EXPECT_DOUBLE_EQ(r.max_speed_sq, 4.0 + 0.5 * 0.5) << "the mobile sphere's speed";
}
