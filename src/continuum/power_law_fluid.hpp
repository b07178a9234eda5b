// The continuum model of the paper's conclusions: an isochoric, slightly compressible
// power-law fluid (paper Eqs. sig1, eta_I_1, phi; doc/DESIGN.md Sec. 6 and 10):
//   sigma = P I - 2 eta D,                     D = (grad v + grad v^T)/2,
//   1/eta_hat = m I^n,  eta_hat = eta/(rho gdot d^2),  I = gdot d / sqrt(P/rho),
//   so eta = rho d^2 gdot / (m I^n) = (rho d^2 / m) gdot^(1-n) (P/(rho d^2))^(n/2),
//   and mu = tau/P = eta gdot / P = I^(2-n)/m,
//   phi(I) = phi_m - r I^s  (one branch, or two split at I_split as in Table 1's bin rows).
// The viscosity diverges as gdot -> 0 (n > 1); the bin solver regularises it with
// gdot_reg = sqrt(gdot^2 + gdot_0^2) (see bin_flow.hpp).
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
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

// phi(I): `low` for I <= split, `high` above (a single branch: low == high). Above
// `held_above`, the largest I the phi fits saw, phi is held at phi(held_above): the
// power law phi_m - r I^s is not extrapolated to the outlet's I ~ 1 (doc/DESIGN.md Sec. 10).
struct SolidFractionLaw {
  SolidFractionBranch low;
  SolidFractionBranch high;
  double split = 0.0;  // I at which the branches meet (ignored when both are equal)
  double held_above = std::numeric_limits<double>::infinity();
};

// A normal-stress ratio P_y'/P or P_z/P (P = tr(sigma)/3) of the fitted law:
// k(I) = k_0 + (k_inf - k_0)/(1 + I_k/I), the fit stage's normal_stress_y/_z (doc/DESIGN.md Sec. 10),
// held at its ends outside [held_below, held_above], the I range of the fit's points: its
// k_0 and k_inf may lie far outside what the data saw. The default, k = 1, is isotropic.
struct StressRatioLaw {
  double k_0 = 1.0, k_inf = 1.0, I_k = 1.0;
  double held_below = 0.0, held_above = std::numeric_limits<double>::infinity();
};
inline double stressRatio(const StressRatioLaw& k, double inertial_number) {
  const double i = std::clamp(inertial_number, k.held_below, k.held_above);
  if (!(i > 0.0)) return k.k_0;
  return k.k_0 + (k.k_inf - k.k_0) / (1.0 + k.I_k / i);
}

// The alternative law (doc/DESIGN.md Sec. 10): Jop's mu(I) = mu_s + (mu_m - mu_s) / (1 + I0/I), which
// saturates at mu_m where the power law's mu = I^(2-n)/m keeps rising; eta = mu(I) P / gdot.
struct JopLaw {
  double mu_s = 0.38, mu_m = 0.65, I0 = 0.3;
};
enum class ViscosityModel { kPowerLaw, kJop };

struct ContinuumLaw {
  MaterialConstants constants;
  ViscosityModel model = ViscosityModel::kPowerLaw;
  ViscosityLaw viscosity;  // the power law (model kPowerLaw)
  JopLaw jop;              // model kJop
  SolidFractionLaw solid_fraction;
  StressRatioLaw normal_stress_y;  // P_y'/P: the incline's sigma_yy = P_y' (k2 = e_y)
  StressRatioLaw normal_stress_z;  // P_z/P: the bin's P = 2 P_in-plane / (3 - P_z/P)
};

// Throws std::invalid_argument naming the field when a parameter is out of range
// (m > 0, 0 < n < 2 so that mu(I) increases; Jop: 0 < mu_s < mu_m, I0 > 0; phi_m in (0, 1],
// r >= 0, s > 0, held_above > 0, constants > 0; stress ratios k_0, k_inf in (0, 3), I_k > 0).
void validate(const ContinuumLaw& law);

inline double solidFraction(const SolidFractionLaw& law, double inertial_number) {
  const double i = std::min(inertial_number, law.held_above);
  const SolidFractionBranch& b = i <= law.split ? law.low : law.high;
  return b.phi_m - b.r * std::pow(i, b.s);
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

// mu(I) of the law's model, the viscosity eta = mu(I) P / gdot, and 1/eta_hat = I^2 / mu(I).
inline double frictionOf(const ContinuumLaw& law, double inertial_number) {
  if (law.model == ViscosityModel::kPowerLaw) return frictionCoefficient(law.viscosity, inertial_number);
  const JopLaw& j = law.jop;
  return j.mu_s + (j.mu_m - j.mu_s) / (1.0 + j.I0 / inertial_number);
}
inline double viscosityOf(const ContinuumLaw& law, double shear_rate, double pressure) {
  if (law.model == ViscosityModel::kPowerLaw) return powerLawViscosity(law, shear_rate, pressure);
  return frictionOf(law, inertialNumber(law.constants, shear_rate, pressure)) * pressure / shear_rate;
}
inline double inverseScaledViscosity(const ContinuumLaw& law, double inertial_number) {
  return inertial_number * inertial_number / frictionOf(law, inertial_number);
}

}  // namespace continuum
