// The closed-form inclined velocity profile (appendix, doc/DESIGN.md typo 4) against a
// numerical integral of the constitutive law it comes from.
#include <gtest/gtest.h>

#include <cmath>

#include "fit/incline_velocity_profile.hpp"

namespace {

struct Inclined {
  double angle_rad, solid_fraction, layer_height, gravity, diameter, density;
};

// Solves mu(I) = I^(2-n)/m = tau/P for I by bisection (mu rises with I for n < 2).
double inertialNumberFor(double mu_target, double m, double n) {
  double lo = 0.0, hi = 10.0;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (std::pow(mid, 2.0 - n) / m < mu_target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// gdot(y) = I(y) d^-1 sqrt(P/rho) with hydrostatic P = rho phi g cos(th) (H - y),
// tau = rho phi g sin(th) (H - y), and mu(I) = tau/P.
double shearRate(const Inclined& f, double m, double n, double y) {
  const double depth = f.layer_height - y;
  const double weight = f.density * f.solid_fraction * f.gravity * depth;
  const double pressure = weight * std::cos(f.angle_rad);
  const double shear_stress = weight * std::sin(f.angle_rad);
  const double i = inertialNumberFor(shear_stress / pressure, m, n);
  return i * std::sqrt(pressure / f.density) / f.diameter;
}

// v_x(y) = int_0^y gdot dy'; with y' = H - u^2 the integrand 2u gdot(H - u^2) is smooth
// up to the free surface, so composite Simpson over u in [sqrt(H - y), sqrt(H)] converges fast.
double integratedVelocity(const Inclined& f, double m, double n, double y) {
  const int intervals = 2000;
  const double u_lo = std::sqrt(f.layer_height - y), u_hi = std::sqrt(f.layer_height);
  const double h = (u_hi - u_lo) / intervals;
  double sum = 0.0;
  for (int k = 0; k <= intervals; ++k) {
    const double u = u_lo + k * h;
    const double weight = (k == 0 || k == intervals) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    const double y_prime = f.layer_height - u * u;
    const double integrand = u > 0.0 ? 2.0 * u * shearRate(f, m, n, y_prime) : 0.0;
    sum += weight * integrand;
  }
  return sum * h / 3.0;
}

TEST(InclineVelocityProfile, MatchesIntegralOfConstitutiveLaw) {
  // Non-unit g, d and rho so that every factor of the closed form is exercised.
  const Inclined f{21.5 * 3.14159265358979323846 / 180.0, 0.58, 18.0, 2.0, 1.5, 3.0};
  fit::InclineVelocityProfile model;
  model.m = 2.024;
  model.gravity = f.gravity;
  model.diameter = f.diameter;
  model.conditions = {{f.angle_rad, f.solid_fraction, f.layer_height}};
  for (double n : {1.905, 1.5}) {
    for (double y : {0.1 * f.layer_height, 0.5 * f.layer_height, 0.9 * f.layer_height, f.layer_height}) {
      const double closed_form = model(&n, y, 0);
      const double numeric = integratedVelocity(f, model.m, n, y);
      EXPECT_NEAR(closed_form / numeric, 1.0, 1e-6) << "n " << n << " y " << y;
    }
  }
}

TEST(InclineVelocityProfile, NoSlipAtBaseAndFlatAboveFreeSurface) {
  fit::InclineVelocityProfile model;
  model.m = 2.0;
  model.conditions = {{0.4, 0.6, 10.0}};
  const double n = 1.9;
  EXPECT_EQ(model(&n, 0.0, 0), 0.0);  // H^1.5 - H^1.5 = 0
  EXPECT_DOUBLE_EQ(model(&n, 12.0, 0), model(&n, 10.0, 0));  // (H - y) clamped at 0 above H
  EXPECT_GT(model(&n, 5.0, 0), 0.0);
}

}  // namespace
