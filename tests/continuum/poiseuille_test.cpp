// Newtonian channel flow on the MAC solver: periodic in x, no-slip walls at y = 0 and
// y = H, body force rho g_x. Exact: u(y) = rho g_x y (H - y) / (2 eta), v = 0, P constant.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "continuum/stokes_system.hpp"

namespace continuum {
namespace {

MacDomain channel(int nx, int ny, double height) {
  MacDomain d;
  d.grid.nx = nx;
  d.grid.ny = ny;
  d.grid.dx = height / ny;
  d.grid.dy = height / ny;
  d.base_faces.assign(nx, BaseCondition::kNoSlipWall);
  d.base_nodes.assign(nx, BaseCondition::kNoSlipWall);
  d.top = TopCondition::kNoSlipWall;
  return d;
}

// max_j |u(y_j) - exact| over the grid's u faces.
double channelError(int ny, double* max_v) {
  const double height = 2.0, eta = 0.7, rho = 1.3, force = 0.9;
  StokesProblem p;
  p.domain = channel(4, ny, height);
  p.viscosity.assign(p.domain.grid.cellCount(), eta);
  p.density.assign(p.domain.grid.cellCount(), rho);
  p.body_x = force;
  const StokesSolution s = solveStokes(p);
  double error = 0.0;
  for (int j = 0; j < ny; ++j) {
    const double y = p.domain.grid.cellY(j);
    const double exact = rho * force * y * (height - y) / (2.0 * eta);
    for (int i = 0; i < 4; ++i) error = std::max(error, std::abs(s.u[p.domain.grid.uFace(i, j)] - exact));
  }
  *max_v = 0.0;
  for (double v : s.v) *max_v = std::max(*max_v, std::abs(v));
  return error;
}

TEST(Poiseuille, ParabolaWithSecondOrderConvergence) {
  double max_v = 0.0;
  const double e1 = channelError(8, &max_v);
  EXPECT_LT(max_v, 1e-12);  // no body force in y and a uniform flow in x: v = 0 exactly
  const double e2 = channelError(16, &max_v);
  const double e3 = channelError(32, &max_v);
  const double order_coarse = std::log2(e1 / e2);
  const double order_fine = std::log2(e2 / e3);
  // Peak u = rho g H^2/(8 eta) = 1.3*0.9*4/5.6 = 0.836; the wall flux u_0/(dy/2) errs by
  // rho g dy/4 per wall, an O(dy^2) error in u: the order is 2.
  EXPECT_GT(e1, 1e-6);  // the scheme is not exact for the parabola, so the order is measurable
  EXPECT_NEAR(order_coarse, 2.0, 0.15);
  EXPECT_NEAR(order_fine, 2.0, 0.15);
  EXPECT_LT(e3, 1e-3 * 0.836);
}

TEST(Poiseuille, ViscosityContrastAcrossTheChannelKeepsTheStressLinear) {
  // Two layers, eta = 1 below y = H/2 and 4 above: the shear stress is still
  // tau(y) = rho g (y_c - y) with zero at y_c; u is continuous and its slope jumps by 4.
  const int ny = 16;
  const double height = 2.0, force = 1.0;
  StokesProblem p;
  p.domain = channel(2, ny, height);
  p.viscosity.resize(p.domain.grid.cellCount());
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < 2; ++i) p.viscosity[p.domain.grid.cell(i, j)] = j < ny / 2 ? 1.0 : 4.0;
  }
  p.density.assign(p.domain.grid.cellCount(), 1.0);
  p.body_x = force;
  const StokesSolution s = solveStokes(p);
  // Integrating du/dy = (y_c - y)/eta(y) with u(0) = u(H) = 0 gives
  // y_c: int_0^1 (y_c - y) dy + int_1^2 (y_c - y)/4 dy = 0 -> (y_c - 1/2) + (y_c - 3/2)/4 = 0 -> y_c = 0.7.
  const double yc = 0.7;
  auto exact = [&](double y) {
    if (y <= 1.0) return yc * y - 0.5 * y * y;
    const double u1 = yc - 0.5;  // u(1)
    return u1 + 0.25 * (yc * (y - 1.0) - 0.5 * (y * y - 1.0));
  };
  for (int j = 0; j < ny; ++j) {
    const double y = p.domain.grid.cellY(j);
    EXPECT_NEAR(s.u[p.domain.grid.uFace(0, j)], exact(y), 2.5e-3) << "y = " << y;
  }
}

// A base that slides with tau_xy = beta u_w (Navier slip) under a no-slip lid:
// u(y) = -G y^2/(2 eta) + A y + B with eta A = beta B and u(H) = 0, G = rho g_x.
double slipChannelError(int ny, double beta, double* slip_velocity) {
  const double height = 2.0, eta = 0.7, rho = 1.3, force = 0.9, big_g = rho * force;
  StokesProblem p;
  p.domain = channel(4, ny, height);
  p.domain.base_nodes.assign(4, BaseCondition::kSlipWall);
  p.domain.base_faces.assign(4, BaseCondition::kSlipWall);
  const double f = beta / (beta + 2.0 * eta / p.domain.grid.dy);
  p.domain.base_shear_fraction.assign(4, f);
  p.viscosity.assign(p.domain.grid.cellCount(), eta);
  p.density.assign(p.domain.grid.cellCount(), rho);
  p.body_x = force;
  const StokesSolution s = solveStokes(p);
  const double b = big_g * height * height / (2.0 * eta * (1.0 + beta * height / eta)), a = beta * b / eta;
  *slip_velocity = (1.0 - f) * s.u[p.domain.grid.uFace(0, 0)];  // u_w of the scheme
  double error = 0.0;
  for (int j = 0; j < ny; ++j) {
    const double y = p.domain.grid.cellY(j);
    const double exact = -big_g * y * y / (2.0 * eta) + a * y + b;
    for (int i = 0; i < 4; ++i) error = std::max(error, std::abs(s.u[p.domain.grid.uFace(i, j)] - exact));
  }
  return error;
}

TEST(Poiseuille, ASlidingBaseGivesTheNavierSlipProfile) {
  const double beta = 0.8;  // the exact slip velocity B = G H^2 / (2 eta (1 + beta H / eta))
  const double exact_slip = 1.3 * 0.9 * 4.0 / (2.0 * 0.7 * (1.0 + beta * 2.0 / 0.7));
  double slip8 = 0.0, slip32 = 0.0;
  const double e1 = slipChannelError(8, beta, &slip8);
  const double e2 = slipChannelError(16, beta, &slip8);
  const double e3 = slipChannelError(32, beta, &slip32);
  EXPECT_GT(e1, 1e-6);
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.3);
  EXPECT_NEAR(std::log2(e2 / e3), 2.0, 0.3);
  EXPECT_NEAR(slip32, exact_slip, 2e-3 * exact_slip);
  // the two limits: a stiff slip law is the no-slip parabola, a weak one slides freely
  double slip_stiff = 0.0;
  slipChannelError(16, 1e12, &slip_stiff);
  EXPECT_LT(std::abs(slip_stiff), 1e-9);
  double slip_weak = 0.0;
  slipChannelError(16, 1e-9, &slip_weak);
  EXPECT_NEAR(slip_weak, 1.3 * 0.9 * 4.0 / (2.0 * 0.7), 1e-3);  // plug sheared only by the lid
}

}  // namespace
}  // namespace continuum
