#include "rheology/local_rheology.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace {

using rheology::computeLocalRheology;
using rheology::LocalFields;
using rheology::LocalRheology;
using rheology::MaterialConstants;

constexpr double kPi = 3.14159265358979323846;

// In-plane rotation (proper), or a reflection when mirrored, as a 3x3 about e_z.
Eigen::Matrix3d inPlaneFrame(double angle, bool mirrored) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  r(0, 0) = std::cos(angle);
  r(1, 0) = std::sin(angle);
  r(0, 1) = -std::sin(angle);
  r(1, 1) = std::cos(angle);
  if (mirrored) r.col(1) = -r.col(1);
  return r;
}

// A generalized Newtonian fluid sigma = diag(P_x', P_y', P_z) - 2 eta D in the frame
// where v_x' = g y', v_y' = psi g x', written in the lab frame `frame` (columns k1, k2, e_z).
struct NewtonianCase {
  double psi = 0.3;
  double amplitude = 0.8;  // g
  double eta = 2.5;
  Eigen::Vector3d pressures{40.0, 38.0, 33.0};
  Eigen::Vector3d fluctuations{0.04, 0.035, 0.02};  // <C'C'>_ii in the k-frame
  double fluctuation_xy = 0.004;                     // off-diagonal in the k-frame
};

LocalFields newtonianFields(const NewtonianCase& c, const Eigen::Matrix3d& frame) {
  Eigen::Matrix3d l = Eigen::Matrix3d::Zero();
  l(0, 1) = c.amplitude;
  l(1, 0) = c.psi * c.amplitude;
  const Eigen::Matrix3d d = 0.5 * (l + l.transpose());
  const Eigen::Matrix3d sigma_frame = Eigen::Matrix3d(c.pressures.asDiagonal()) - 2.0 * c.eta * d;
  Eigen::Matrix3d fluct_frame = c.fluctuations.asDiagonal();
  fluct_frame(0, 1) = fluct_frame(1, 0) = c.fluctuation_xy;
  LocalFields f;
  f.velocity = Eigen::Vector3d(0.3, -1.2, 0.01);
  f.velocity_gradient = frame * l * frame.transpose();
  f.solid_fraction = 0.61;
  f.stress = frame * sigma_frame * frame.transpose();
  f.fluctuation = frame * fluct_frame * frame.transpose();
  return f;
}

TEST(LocalRheology, NewtonianFluidInRotatedFrameRecoversEtaPressuresAndMu) {
  const NewtonianCase c;
  const MaterialConstants constants{1.1, 2.0};  // non-unit d, rho catch a missing factor
  for (double angle : {0.0, 0.4, 1.9, -2.8}) {
    for (bool mirrored : {false, true}) {
      const LocalRheology r = computeLocalRheology(newtonianFields(c, inPlaneFrame(angle, mirrored)), constants);
      const double gdot = (1.0 + c.psi) * c.amplitude;  // 2 D_x'y' = (1 + psi) g
      const double p = c.pressures.sum() / 3.0;          // tr(sigma)/3; D is traceless
      EXPECT_NEAR(r.flow_type, c.psi, 1e-10);
      EXPECT_NEAR(r.shear_rate, gdot, 1e-10);
      EXPECT_NEAR(r.viscosity, c.eta, 1e-10);
      EXPECT_NEAR(r.pressure_components[0], c.pressures(0), 1e-10);
      EXPECT_NEAR(r.pressure_components[1], c.pressures(1), 1e-10);
      EXPECT_NEAR(r.pressure_components[2], c.pressures(2), 1e-10);
      EXPECT_NEAR(r.pressure, p, 1e-10);
      EXPECT_NEAR(r.shear_stress, c.eta * gdot, 1e-10);  // tau_x'y' = 2 eta D_x'y'
      EXPECT_NEAR(r.friction, c.eta * gdot / p, 1e-10);
      const double inertial = gdot * 1.1 / std::sqrt(p / 2.0);  // gdot d / sqrt(P/rho)
      EXPECT_NEAR(r.inertial_number, inertial, 1e-10);
      EXPECT_NEAR(r.viscosity_by_shear_rate, c.eta / (2.0 * gdot * 1.1 * 1.1), 1e-10);
      EXPECT_NEAR(r.viscosity_by_shear_rate, r.friction / (inertial * inertial), 1e-10);  // mu/I^2
      EXPECT_NEAR(r.shear_reynolds_number, 2.0 * gdot * 1.1 * 1.1 / c.eta, 1e-10);
      EXPECT_NEAR(r.first_normal_stress_difference, (c.pressures(0) - c.pressures(1)) / p, 1e-10);
      EXPECT_NEAR(r.pressure_ratios[1], c.pressures(1) / p, 1e-10);  // P_y'/P = 38/37
      EXPECT_NEAR(r.pressure_ratios[2], c.pressures(2) / p, 1e-10);
      EXPECT_NEAR(r.pressure_ratios[0] + r.pressure_ratios[1] + r.pressure_ratios[2], 3.0, 1e-10);
      EXPECT_NEAR(r.second_normal_stress_difference, (c.pressures(1) - c.pressures(2)) / p, 1e-10);
      EXPECT_NEAR(r.pressure_by_shear_rate[1], c.pressures(1) / (2.0 * gdot * gdot * 1.21), 1e-10);
      // In the k-frame D's major axis is at 45 deg; tau = diag(P - P_x', P - P_y') + 2 eta D has
      // its major axis at theta, tan 2 theta = 2 tau_x'y' / (tau_x'x' - tau_y'y'), so alpha = theta - 45.
      const double theta = 0.5 * std::atan2(2.0 * c.eta * gdot, c.pressures(1) - c.pressures(0)) * 180.0 / kPi;
      EXPECT_NEAR(r.alignment_angle, theta - 45.0, 1e-8);
      EXPECT_NEAR(r.solid_fraction, 0.61, 0.0);
      EXPECT_NEAR(r.speed, std::sqrt(0.09 + 1.44 + 0.0001), 1e-14);
    }
  }
}

TEST(LocalRheology, FluctuationComponentsAreTakenInTheTransformedFrame) {
  const NewtonianCase c;
  const MaterialConstants constants{1.0, 1.5};
  const LocalRheology r = computeLocalRheology(newtonianFields(c, inPlaneFrame(0.7, false)), constants);
  const double gdot = (1.0 + c.psi) * c.amplitude;
  const double u2 = c.fluctuations.sum();  // the trace is frame-invariant
  const double p = c.pressures.sum() / 3.0;
  EXPECT_NEAR(r.fluctuation_speed, std::sqrt(u2), 1e-12);
  EXPECT_NEAR(r.scaled_fluctuation_squared, u2 / (p / 1.5), 1e-12);
  EXPECT_NEAR(r.viscosity_by_fluctuation, c.eta / (1.5 * std::sqrt(u2)), 1e-12);  // eta/(rho u d)
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r.fluctuation_components[i], std::sqrt(c.fluctuations(i)), 1e-12);
    EXPECT_NEAR(r.fluctuation_by_shear_rate[i], std::sqrt(c.fluctuations(i)) / gdot, 1e-12);
    EXPECT_NEAR(r.pressure_by_fluctuation[i], c.pressures(i) / (1.5 * c.fluctuations(i)), 1e-10);
  }
}

TEST(LocalRheology, LabShearStressesKeepTheAsymmetryOfSigma) {
  LocalFields f;
  f.velocity_gradient(0, 1) = 1.0;
  f.stress << 10.0, -0.7, 0.0, -0.5, 10.0, 0.0, 0.0, 0.0, 9.0;
  const LocalRheology r = computeLocalRheology(f, MaterialConstants{});
  EXPECT_DOUBLE_EQ(r.lab_shear_stress_xy, 0.7);  // tau_xy = -sigma_xy
  EXPECT_DOUBLE_EQ(r.lab_shear_stress_yx, 0.5);  // tau_yx = -sigma_yx
  // Simple shear, frame = lab axes: tau_x'y' = k1.tau.k2 = tau_xy.
  EXPECT_NEAR(r.shear_stress, 0.7, 1e-14);
}

TEST(LocalRheology, ZeroShearRateGivesNaNRheologyButFinitePressure) {
  LocalFields f;
  f.velocity_gradient(0, 1) = 0.5;
  f.velocity_gradient(1, 0) = -0.5;  // solid rotation
  f.stress = 3.0 * Eigen::Matrix3d::Identity();
  const LocalRheology r = computeLocalRheology(f, MaterialConstants{});
  EXPECT_DOUBLE_EQ(r.pressure, 3.0);      // tr(3 I)/3
  EXPECT_DOUBLE_EQ(r.pressure_components[2], 3.0);  // sigma_zz needs no frame
  EXPECT_DOUBLE_EQ(r.flow_type, -1.0);
  EXPECT_TRUE(std::isnan(r.viscosity));
  EXPECT_TRUE(std::isnan(r.friction));
  EXPECT_TRUE(std::isnan(r.pressure_components[0]));
  EXPECT_TRUE(std::isnan(r.alignment_angle));
}

Eigen::Matrix2d rotation2(double degrees) {
  const double a = degrees * kPi / 180.0;
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}

TEST(AlignmentAngle, ColinearTensorsGiveZeroAndRotatedOnesTheirAngle) {
  Eigen::Matrix2d d;
  d << 0.2, 0.5, 0.5, -0.2;  // a deformation rate with tilted principal axes
  const Eigen::Matrix2d offset = 4.0 * Eigen::Matrix2d::Identity();  // shifts no eigenvector
  EXPECT_NEAR(rheology::principalAxisAngleDegrees(3.0 * d + offset, d), 0.0, 1e-6);
  for (double degrees : {15.0, 40.0, 75.0}) {
    const Eigen::Matrix2d tau = rotation2(degrees) * (3.0 * d) * rotation2(degrees).transpose() + offset;
    EXPECT_NEAR(rheology::principalAxisAngleDegrees(tau, d), degrees, 1e-9);
  }
  // Axes are lines: a rotation by 105 deg leaves 180 - 105 = 75 deg between them.
  const Eigen::Matrix2d tau105 = rotation2(105.0) * d * rotation2(105.0).transpose();
  EXPECT_NEAR(rheology::principalAxisAngleDegrees(tau105, d), 75.0, 1e-9);
  // tau anti-aligned (-D): its positive eigenvalue lies on D's compressive axis, 90 deg.
  EXPECT_NEAR(rheology::principalAxisAngleDegrees(-d, d), 90.0, 1e-6);
}

TEST(AlignmentAngle, IsotropicStressHasNoPrincipalDirection) {
  Eigen::Matrix2d d;
  d << 0.0, 1.0, 1.0, 0.0;
  EXPECT_TRUE(std::isnan(rheology::principalAxisAngleDegrees(2.0 * Eigen::Matrix2d::Identity(), d)));
}

TEST(QuantityTable, NamesAreUniqueAndMapToTheirMembers) {
  const std::set<std::string_view> unique(rheology::kQuantityNames.begin(), rheology::kQuantityNames.end());
  EXPECT_EQ(unique.size(), rheology::kQuantityNames.size());
  LocalRheology r;
  r.friction = 0.31;
  r.pressure_components = {1.0, 2.0, 3.0};
  r.pressure_by_fluctuation = {4.0, 5.0, 6.0};
  r.shear_reynolds_number = 0.05;
  r.pressure_ratios = {7.0, 8.0, 9.0};
  r.flow_type = -0.25;
  auto value = [&](std::string_view name) {
    for (std::size_t q = 0; q < rheology::kQuantityNames.size(); ++q) {
      if (rheology::kQuantityNames[q] == name) return rheology::quantityValue(r, q);
    }
    ADD_FAILURE() << "no quantity " << name;
    return 0.0;
  };
  EXPECT_EQ(value("mu"), 0.31);
  EXPECT_EQ(value("P_y"), 2.0);
  EXPECT_EQ(value("Phat_z"), 6.0);
  EXPECT_EQ(value("Re_G"), 0.05);
  EXPECT_EQ(value("psi"), -0.25);
  EXPECT_EQ(value("P_y_by_P"), 8.0);
  EXPECT_EQ(value("P_z_by_P"), 9.0);
  EXPECT_THROW(rheology::quantityValue(r, rheology::kQuantityNames.size()), std::invalid_argument);
}

}  // namespace
