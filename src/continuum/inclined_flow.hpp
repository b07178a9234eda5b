// Steady, fully developed flow of the power-law fluid down a rough incline
// (paper Appendix; doc/DESIGN.md Sec. 6 "profile" and 10, typo 4). x down-slope, y normal to the base,
// free surface at y = H. The momentum balance gives, for any phi(y),
//   tau_xy(y) = rho g sin(theta) int_y^H phi dy',   sigma_yy(y) = rho g cos(theta) int_y^H phi dy'.
// The law's pressure is P = tr(sigma)/3 = sigma_yy / k_y(I), k_y = P_y'/P the fitted
// normal-stress ratio (the shear plane's normal is k2 = e_y), so (doc/DESIGN.md Sec. 10)
//   mu = tau/P = tan(theta) k_y(I),   mu(I) = I^(2-n)/m  (or Jop's),
// fix one I and phi = phi(I), both constant across the layer, and
//   gdot(y) = I sqrt(P(y)/rho)/d,  v_x(y) = int_0^y gdot dy'.
// The integrals are done numerically (phi is evaluated from its law, never assumed);
// with phi constant and k_y = 1 (the appendix's P = sigma_yy) they reduce to its closed form
//   v_x = 2/(3d) (m tan theta)^(1/(2-n)) (g phi cos theta)^(1/2) (H^(3/2) - (H-y)^(3/2)).
#pragma once
#include <vector>

#include "continuum/power_law_fluid.hpp"

namespace continuum {

struct InclinedFlowSettings {
  double angle_deg = 22.5;      // theta
  double layer_height = 36.0;   // H, from the base to the free surface (d)
  int samples = 201;            // points y_k = H k/(samples-1) of the returned profile
  int quadrature_cells = 16;    // Gauss-Legendre cells per integral
};

struct InclinedFlowProfile {
  double angle_deg = 0.0;
  double layer_height = 0.0;
  double friction = 0.0;         // mu = tan(theta) k_y(I)
  double normal_stress_ratio = 0.0;  // k_y(I) = P_y'/P
  double inertial_number = 0.0;  // I where mu(I) = tan(theta) k_y(I)
  double solid_fraction = 0.0;   // phi(I)
  std::vector<double> height;        // y_k
  std::vector<double> velocity;      // v_x(y_k)
  std::vector<double> shear_rate;    // gdot(y_k)
  std::vector<double> pressure;      // P(y_k) = sigma_yy / k_y
  std::vector<double> shear_stress;  // |tau_xy|(y_k)
  double surface_velocity = 0.0;     // v_x(H)
  double mass_flow_rate_per_width = 0.0;  // int_0^H rho phi v_x dy (per unit width in z)
};

// Throws std::invalid_argument naming the field if 0 < theta < 90 deg, H > 0,
// samples >= 2 or quadrature_cells >= 1 is violated, or the law is invalid; and when
// the law has no steady layer at theta (no I in [1e-10, 10] with mu(I) = tan(theta) k_y(I)).
// Where mu(I) - tan(theta) k_y(I) changes sign more than once, the lowest such I is taken.
InclinedFlowProfile solveInclinedFlow(const ContinuumLaw& law, const InclinedFlowSettings& settings);

// How the layer answers a law that misses the data by a fraction r, in 1/eta_hat = m I^n or
// in k_y: at fixed mu = tan(theta) k_y, I = (m mu)^(1/(2-n)), so the data's I is the law's
// times (1 + r)^(1/(2-n)), about 1 + 12 r at n = 1.92.
double inertialNumberFactor(double relative_miss, double n);
// The data's v_x over the law's, phi(I) aside: gdot = I sqrt(P/rho)/d with P = sigma_yy/k_y,
// so F(r_eta) F(r_k) / sqrt(1 + r_k), F = inertialNumberFactor.
double velocityFactor(double miss_inverse_eta_hat, double miss_normal_stress_y, double n);

// The appendix's closed form (corrected, doc/DESIGN.md typo 4), for a constant phi.
double appendixVelocity(const ContinuumLaw& law, double angle_deg, double layer_height,
                        double solid_fraction, double height);

}  // namespace continuum
