#include "rheology/local_rheology.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rheology {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

// Unit eigenvector of the larger eigenvalue of a symmetric 2x2; NaN when degenerate.
Eigen::Vector2d majorAxis(const Eigen::Matrix2d& symmetric) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(symmetric);
  const Eigen::Vector2d values = solver.eigenvalues();
  const double spread = values(1) - values(0);
  const double size = symmetric.cwiseAbs().maxCoeff();
  // A relative gap at rounding level means an isotropic tensor: no principal direction.
  if (!(spread > 1e-12 * size)) return Eigen::Vector2d::Constant(kNaN);
  return solver.eigenvectors().col(1).normalized();
}

}  // namespace

double principalAxisAngleDegrees(const Eigen::Matrix2d& deviatoric_stress,
                                 const Eigen::Matrix2d& deformation_rate) {
  if (!deviatoric_stress.allFinite() || !deformation_rate.allFinite()) return kNaN;
  // tau may be slightly non-symmetric (finite sampling); its principal axes are those
  // of the symmetric part.
  const Eigen::Vector2d stress_axis = majorAxis(0.5 * (deviatoric_stress + deviatoric_stress.transpose()));
  const Eigen::Vector2d rate_axis = majorAxis(0.5 * (deformation_rate + deformation_rate.transpose()));
  const double cosine = std::abs(stress_axis.dot(rate_axis));
  if (std::isnan(cosine)) return kNaN;  // std::min would turn a NaN into 1
  return std::acos(std::min(1.0, cosine)) * kDegreesPerRadian;
}

LocalRheology computeLocalRheology(const LocalFields& fields, const MaterialConstants& constants) {
  const double d = constants.particle_diameter;
  const double rho = constants.particle_density;
  LocalRheology r;
  r.speed = fields.velocity.norm();
  r.velocity_x = fields.velocity(0);
  r.velocity_y = fields.velocity(1);
  r.solid_fraction = fields.solid_fraction;

  const FlowType flow = classifyFlow(fields.velocity_gradient.topLeftCorner<2, 2>());
  r.shear_rate = flow.shear_rate;
  r.divergence = flow.divergence;
  r.scaled_dilation = flow.scaled_dilation;
  r.flow_type = flow.flow_type;

  const Eigen::Matrix3d& sigma = fields.stress;
  r.pressure = sigma.trace() / 3.0;
  const Eigen::Matrix3d tau = -sigma + r.pressure * Eigen::Matrix3d::Identity();
  r.lab_shear_stress_xy = tau(0, 1);
  r.lab_shear_stress_yx = tau(1, 0);
  r.alignment_angle = principalAxisAngleDegrees(tau.topLeftCorner<2, 2>(), flow.deformation_rate);

  // The transformed frame as columns (k1, k2, e_z); its components are R^T T R.
  Eigen::Matrix3d frame = Eigen::Matrix3d::Zero();
  frame.block<2, 1>(0, 0) = flow.k1;
  frame.block<2, 1>(0, 1) = flow.k2;
  frame(2, 2) = 1.0;
  const Eigen::Matrix3d sigma_frame = frame.transpose() * sigma * frame;
  const Eigen::Matrix3d fluct_frame = frame.transpose() * fields.fluctuation * frame;
  const double deformation_xy = flow.k1.dot(flow.deformation_rate * flow.k2);

  r.pressure_components = {sigma_frame(0, 0), sigma_frame(1, 1), sigma(2, 2)};
  r.shear_stress = frame.col(0).dot(tau * frame.col(1));
  r.viscosity = r.shear_stress / (2.0 * deformation_xy);
  r.friction = std::abs(r.shear_stress) / r.pressure;
  r.inertial_number = r.shear_rate * d / std::sqrt(r.pressure / rho);

  const double u_squared = fields.fluctuation.trace();
  r.fluctuation_speed = std::sqrt(u_squared);
  r.scaled_fluctuation_squared = u_squared / (r.pressure / rho);
  r.viscosity_by_fluctuation = r.viscosity / (rho * r.fluctuation_speed * d);
  r.viscosity_by_shear_rate = r.viscosity / (rho * r.shear_rate * d * d);
  r.shear_reynolds_number = 1.0 / r.viscosity_by_shear_rate;
  r.first_normal_stress_difference = (sigma_frame(0, 0) - sigma_frame(1, 1)) / r.pressure;
  r.second_normal_stress_difference = (sigma_frame(1, 1) - sigma(2, 2)) / r.pressure;

  const std::array<double, 3> fluct_diagonal = {fluct_frame(0, 0), fluct_frame(1, 1),
                                                fields.fluctuation(2, 2)};
  for (int i = 0; i < 3; ++i) {
    const double p_i = r.pressure_components[i];
    r.fluctuation_components[i] = std::sqrt(fluct_diagonal[i]);
    r.pressure_by_shear_rate[i] = p_i / (rho * r.shear_rate * r.shear_rate * d * d);
    r.fluctuation_by_shear_rate[i] = r.fluctuation_components[i] / (r.shear_rate * d);
    r.pressure_by_fluctuation[i] = p_i / (rho * fluct_diagonal[i]);
    r.pressure_ratios[i] = p_i / r.pressure;
  }
  return r;
}

double quantityValue(const LocalRheology& r, std::size_t index) {
  switch (index) {
    case 0: return r.speed;
    case 1: return r.velocity_x;
    case 2: return r.velocity_y;
    case 3: return r.solid_fraction;
    case 4: return r.shear_rate;
    case 5: return r.divergence;
    case 6: return r.scaled_dilation;
    case 7: return r.flow_type;
    case 8: return r.pressure;
    case 9: return r.pressure_components[0];
    case 10: return r.pressure_components[1];
    case 11: return r.pressure_components[2];
    case 12: return r.shear_stress;
    case 13: return r.viscosity;
    case 14: return r.friction;
    case 15: return r.inertial_number;
    case 16: return r.fluctuation_speed;
    case 17: return r.scaled_fluctuation_squared;
    case 18: return r.viscosity_by_fluctuation;
    case 19: return r.viscosity_by_shear_rate;
    case 20: return r.first_normal_stress_difference;
    case 21: return r.second_normal_stress_difference;
    case 22: return r.pressure_by_shear_rate[0];
    case 23: return r.pressure_by_shear_rate[1];
    case 24: return r.pressure_by_shear_rate[2];
    case 25: return r.fluctuation_components[0];
    case 26: return r.fluctuation_components[1];
    case 27: return r.fluctuation_components[2];
    case 28: return r.fluctuation_by_shear_rate[0];
    case 29: return r.fluctuation_by_shear_rate[1];
    case 30: return r.fluctuation_by_shear_rate[2];
    case 31: return r.pressure_by_fluctuation[0];
    case 32: return r.pressure_by_fluctuation[1];
    case 33: return r.pressure_by_fluctuation[2];
    case 34: return r.alignment_angle;
    case 35: return r.lab_shear_stress_xy;
    case 36: return r.lab_shear_stress_yx;
    case 37: return r.shear_reynolds_number;
    case 38: return r.pressure_ratios[0];
    case 39: return r.pressure_ratios[1];
    case 40: return r.pressure_ratios[2];
    default:
      throw std::invalid_argument("quantity index " + std::to_string(index) + " out of range [0, " +
                                  std::to_string(kQuantityNames.size()) + ")");
  }
}

}  // namespace rheology
