// Local rheology at one grid point in the transformed frame (paper Sec. III.B-D;
// doc/DESIGN.md Sec. 5, typo 3). Frame (k1, k2, e_z) from flow_type.hpp. Stress sigma is
// compressive-positive, 3x3, sigma_ij row-major; <CC> the fluctuation tensor.
//
//   P_x' = k1.sigma.k1, P_y' = k2.sigma.k2, P_z = sigma_zz, P = tr(sigma)/3
//   tau = -sigma + P I,  tau_x'y' = k1.tau.k2,  D_x'y' = k1.D.k2 = gdot/2
//   eta = tau_x'y' / (2 D_x'y')   (typo 3: with tau, not sigma)
//   mu = |tau_x'y'| / P,  I = gdot d / sqrt(P/rho)
//   u^2 = tr<CC>,  u_bar2 = u^2/(P/rho),  eta_bar = eta/(rho u d)
//   eta_hat = eta/(rho gdot d^2),  Re_G = 1/eta_hat
//   N1 = (sigma_x'x' - sigma_y'y')/P,  N2 = (sigma_y'y' - sigma_zz)/P
//   P_i/P: the normal-stress ratios the continuum needs beside mu (doc/DESIGN.md Sec. 10)
//   u_x' = sqrt(k1.<CC>.k1), u_y' = sqrt(k2.<CC>.k2), u_z = sqrt(<CC>_zz)
//   Pbar_i = P_i/(rho gdot^2 d^2), ubar_i = u_i/(gdot d), Phat_i = P_i/(rho u_i^2)
//   alpha: angle between the principal directions of tau and D (in-plane), deg
//   tau_xy = -sigma_xy, tau_yx = -sigma_yx in the lab frame (symmetry check, fig5).
//
// Sign of eta: signed, eta = tau_x'y'/(2 D_x'y'). The frame makes D_x'y' = gdot/2 > 0,
// so eta > 0 exactly when the shear stress opposes the deformation as in the DEM
// flows; then eta_hat = mu/I^2 (paper Eq. eta_hat_mu). A point with tau_x'y' < 0
// keeps eta < 0 (mu stays |tau_x'y'|/P) so that such points are visible, not hidden.
// rho is the particle material density (I uses it, not the bulk density rho phi).
// Quantities that are undefined (gdot = 0, P <= 0, empty boxes) come out NaN.
#pragma once
#include <Eigen/Dense>
#include <array>
#include <string_view>

#include "rheology/flow_type.hpp"

namespace rheology {

struct MaterialConstants {
  double particle_diameter = 1.0;  // d
  double particle_density = 1.0;   // rho (material)
};

// The coarse-grained fields at one grid point (fields.h5, z-averaged).
struct LocalFields {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();           // v
  Eigen::Matrix3d velocity_gradient = Eigen::Matrix3d::Zero();  // (grad v)_ij = dv_i/dx_j
  double solid_fraction = 0.0;                                  // phi
  Eigen::Matrix3d stress = Eigen::Matrix3d::Zero();             // sigma, compressive-positive
  Eigen::Matrix3d fluctuation = Eigen::Matrix3d::Zero();        // <C_i C_j>
};

struct LocalRheology {
  double speed = 0.0;                    // |v|
  double velocity_x = 0.0;               // v_x (lab)
  double velocity_y = 0.0;               // v_y (lab)
  double solid_fraction = 0.0;           // phi
  double shear_rate = 0.0;               // gdot
  double divergence = 0.0;               // div v
  double scaled_dilation = 0.0;          // eps
  double flow_type = 0.0;                // psi
  double pressure = 0.0;                 // P
  std::array<double, 3> pressure_components{};  // P_x', P_y', P_z
  double shear_stress = 0.0;             // tau_x'y'
  double viscosity = 0.0;                // eta
  double friction = 0.0;                 // mu
  double inertial_number = 0.0;          // I
  double fluctuation_speed = 0.0;        // u
  double scaled_fluctuation_squared = 0.0;      // u_bar^2
  double viscosity_by_fluctuation = 0.0;        // eta_bar
  double viscosity_by_shear_rate = 0.0;         // eta_hat
  double first_normal_stress_difference = 0.0;  // N1
  double second_normal_stress_difference = 0.0; // N2
  std::array<double, 3> pressure_by_shear_rate{};        // Pbar_i
  std::array<double, 3> fluctuation_components{};        // u_x', u_y', u_z
  std::array<double, 3> fluctuation_by_shear_rate{};     // ubar_i
  std::array<double, 3> pressure_by_fluctuation{};       // Phat_i
  std::array<double, 3> pressure_ratios{};               // P_x'/P, P_y'/P, P_z/P
  double alignment_angle = 0.0;          // alpha, degrees in [0, 90]
  double lab_shear_stress_xy = 0.0;      // tau_xy
  double lab_shear_stress_yx = 0.0;      // tau_yx
  double shear_reynolds_number = 0.0;    // Re_G
};

LocalRheology computeLocalRheology(const LocalFields& fields, const MaterialConstants& constants);

// alpha in degrees, 0..90: angle between the eigenvectors of the larger eigenvalues of
// the in-plane tau (symmetric part) and of D. The larger eigenvalue of the in-plane tau
// is the positive one of its in-plane deviator (a shift by a multiple of I changes no
// eigenvector), which pairs the "eigenvalues of the same sign" of the paper. NaN when
// either tensor is isotropic in the plane (no principal direction).
double principalAxisAngleDegrees(const Eigen::Matrix2d& deviatoric_stress,
                                 const Eigen::Matrix2d& deformation_rate);

// The derived quantities by their rheology.h5 names, each tied to its member.
double quantityValue(const LocalRheology& r, std::size_t index);
inline constexpr std::array<std::string_view, 41> kQuantityNames = {
    "speed",   "v_x",     "v_y",     "phi",     "gdot",    "div_v",  "eps",     "psi",
    "P",       "P_x",     "P_y",     "P_z",     "tau_xy_prime",      "eta",     "mu",
    "I",       "u",       "u_bar2",  "eta_bar", "eta_hat", "N1",     "N2",      "Pbar_x",
    "Pbar_y",  "Pbar_z",  "u_x",     "u_y",     "u_z",     "ubar_x", "ubar_y",  "ubar_z",
    "Phat_x",  "Phat_y",  "Phat_z",  "alpha",   "tau_xy",  "tau_yx", "Re_G",
    "P_x_by_P", "P_y_by_P", "P_z_by_P"};

}  // namespace rheology
