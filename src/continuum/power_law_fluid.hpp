// The continuum model of the paper's conclusions: an isochoric, slightly compressible
// power-law fluid (paper Eqs. sig1, eta_I_1, phi; DESIGN Sec. 5-6):
//   sigma = P I - 2 eta D,                     D = (grad v + grad v^T)/2,
//   1/eta_hat = m I^n,  eta_hat = eta/(rho gdot d^2),  I = gdot d / sqrt(P/rho),
//   so eta = rho d^2 gdot / (m I^n) = (rho d^2 / m) gdot^(1-n) (P/(rho d^2))^(n/2),
//   and mu = tau/P = eta gdot / P = I^(2-n)/m,
//   phi(I) = phi_m - r I^s  (one branch, or two split at I_split as in Table 1's bin rows).
// The viscosity diverges as gdot -> 0 (n > 1); the bin solver regularises it with
// gdot_reg = sqrt(gdot^2 + gdot_0^2) (see bin_flow.hpp).
#pragma once
#include <cmath>
#include <stdexcept>
#include <string>

namespace continuum {

struct MaterialConstants {
  double density = 1.0;   // rho, particle material density
  double diameter = 1.0;  // d
  double gravity = 1.0;   // g
};

// 1/eta_hat = m I^n.
struct ViscosityLaw {
  double m = 2.024;  // prefactor (paper Sec. III.C, inclined fit)
  double n = 1.922;  // exponent
};

// phi = phi_m - r I^s.
struct SolidFractionBranch {
  double phi_m = 0.64;
  double r = 0.077;
  double s = 0.163;
};

// phi(I): `low` for I <= split, `high` above (a single branch: low == high).
struct SolidFractionLaw {
  SolidFractionBranch low;
  SolidFractionBranch high;
  double split = 0.0;  // I at which the branches meet (ignored when both are equal)
};

struct ContinuumLaw {
  MaterialConstants constants;
  ViscosityLaw viscosity;
  SolidFractionLaw solid_fraction;
};

// Throws std::invalid_argument naming the field when a parameter is out of range
// (m > 0, 0 < n < 2 so that mu(I) increases, phi_m in (0, 1], r >= 0, s > 0, constants > 0).
void validate(const ContinuumLaw& law);

inline double solidFraction(const SolidFractionLaw& law, double inertial_number) {
  const SolidFractionBranch& b = inertial_number <= law.split ? law.low : law.high;
  return b.phi_m - b.r * std::pow(inertial_number, b.s);
}

// I = gdot d / sqrt(P/rho).
inline double inertialNumber(const MaterialConstants& c, double shear_rate, double pressure) {
  return shear_rate * c.diameter / std::sqrt(pressure / c.density);
}

// eta = rho gdot d^2 / (m I^n) (paper Eq. eta_I_1), for gdot > 0, P > 0.
inline double powerLawViscosity(const ContinuumLaw& law, double shear_rate, double pressure) {
  const MaterialConstants& c = law.constants;
  const double inertial = inertialNumber(c, shear_rate, pressure);
  return c.density * shear_rate * c.diameter * c.diameter /
         (law.viscosity.m * std::pow(inertial, law.viscosity.n));
}

// mu = I^(2-n)/m and its inverse I = (m mu)^(1/(2-n)).
inline double frictionCoefficient(const ViscosityLaw& law, double inertial_number) {
  return std::pow(inertial_number, 2.0 - law.n) / law.m;
}
inline double inertialNumberForFriction(const ViscosityLaw& law, double friction) {
  return std::pow(law.m * friction, 1.0 / (2.0 - law.n));
}

}  // namespace continuum
