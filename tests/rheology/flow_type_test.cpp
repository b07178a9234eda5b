#include "rheology/flow_type.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using rheology::classifyFlow;
using rheology::FlowType;

constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix2d rotation(double angle) {
  Eigen::Matrix2d r;
  r << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return r;
}

// The paper's canonical flow v_x' = g y', v_y' = psi g x' (grad v_ij = dv_i/dx_j),
// seen from a frame rotated by `angle`: grad v = R L R^T.
Eigen::Matrix2d canonicalFlow(double psi, double amplitude, double angle) {
  Eigen::Matrix2d l;
  l << 0.0, amplitude, psi * amplitude, 0.0;
  const Eigen::Matrix2d r = rotation(angle);
  return r * l * r.transpose();
}

const std::vector<double> kAngles = {0.0, 0.3, 1.1, 2.5, -0.7, kPi / 2 + 0.2};

void expectCanonicalForm(const FlowType& flow, const Eigen::Matrix2d& grad_v, double psi, double amplitude) {
  const Eigen::Matrix2d g = rheology::tracelessGradient(grad_v);
  EXPECT_NEAR(flow.k1.norm(), 1.0, 1e-12);
  EXPECT_NEAR(flow.k2.norm(), 1.0, 1e-12);
  EXPECT_NEAR(flow.k1.dot(flow.k2), 0.0, 1e-12);
  EXPECT_NEAR(flow.k1.dot(g * flow.k1), 0.0, 1e-12);               // no stretching along x'
  EXPECT_NEAR(flow.k2.dot(g * flow.k2), 0.0, 1e-12);               // nor along y'
  EXPECT_NEAR(flow.k1.dot(g * flow.k2), amplitude, 1e-12);         // dv_x'/dy' = g
  EXPECT_NEAR(flow.k2.dot(g * flow.k1), psi * amplitude, 1e-12);   // dv_y'/dx' = psi g
}

TEST(FlowType, SimpleShearInLabFrameHasPsiZeroAndFlowDirectionX) {
  Eigen::Matrix2d grad_v;
  grad_v << 0.0, 2.0, 0.0, 0.0;  // v_x = 2 y
  const FlowType flow = classifyFlow(grad_v);
  EXPECT_NEAR(flow.flow_type, 0.0, 1e-14);   // |omega| = gdot = 2
  EXPECT_NEAR(flow.shear_rate, 2.0, 1e-14);  // D_xy = 1, gdot = 2 |D_xy|
  EXPECT_NEAR(std::abs(flow.k1.x()), 1.0, 1e-14);  // streamline direction e_x
  EXPECT_NEAR(std::abs(flow.k2.y()), 1.0, 1e-14);  // gradient direction e_y
}

TEST(FlowType, CanonicalFlowsAtArbitraryAnglesRecoverPsiAndShearRate) {
  const double g = 0.7;
  for (double psi : {0.0, 1.0, 0.5, -0.4}) {
    for (double angle : kAngles) {
      const Eigen::Matrix2d grad_v = canonicalFlow(psi, g, angle);
      const FlowType flow = classifyFlow(grad_v);
      EXPECT_NEAR(flow.flow_type, psi, 1e-12) << "psi " << psi << " angle " << angle;
      // D_x'y' = (1 + psi) g / 2, so gdot = 2 D_x'y' = (1 + psi) g.
      EXPECT_NEAR(flow.shear_rate, (1.0 + psi) * g, 1e-12);
      // omega = psi g - g.
      EXPECT_NEAR(flow.vorticity, (psi - 1.0) * g, 1e-12);
      expectCanonicalForm(flow, grad_v, psi, g);
    }
  }
}

TEST(FlowType, MirroredFlowsWithPositiveVorticityStayInMinusOneToOne) {
  // grad v = L^T, e.g. v_y = g x for psi = 0: omega = (1 - psi) g > 0. The paper's fixed
  // labelling would give psi = -lambda1/lambda2 = -g/0 there; the swapped one gives psi.
  const double g = 1.3;
  for (double psi : {0.0, 0.5}) {
    for (double angle : kAngles) {
      const Eigen::Matrix2d grad_v = canonicalFlow(psi, g, angle).transpose();
      const FlowType flow = classifyFlow(grad_v);
      EXPECT_NEAR(flow.flow_type, psi, 1e-12);
      EXPECT_NEAR(flow.shear_rate, (1.0 + psi) * g, 1e-12);  // L^T has the D of L
      EXPECT_GT(flow.vorticity, 0.0);
      expectCanonicalForm(flow, grad_v, psi, g);
    }
  }
}

TEST(FlowType, SolidRotationHasPsiMinusOneAndNoFrame) {
  for (double angle : kAngles) {
    for (double omega : {0.8, -0.8}) {
      const FlowType flow = classifyFlow(canonicalFlow(-1.0, omega, angle));
      EXPECT_NEAR(flow.flow_type, -1.0, 1e-12);  // gdot = 0, psi = -|omega|/|omega|
      EXPECT_NEAR(flow.shear_rate, 0.0, 1e-12);  // D = 0 for a rigid rotation
      EXPECT_NEAR(flow.vorticity, -2.0 * omega, 1e-12);  // omega = psi g - g = -2 g
      EXPECT_TRUE(std::isnan(flow.k1.x()));
      EXPECT_TRUE(std::isnan(flow.scaled_dilation));
    }
  }
}

TEST(FlowType, NoFlowAndNonFiniteInputGiveNaNWithoutThrowing) {
  const FlowType still = classifyFlow(Eigen::Matrix2d::Zero());
  EXPECT_EQ(still.shear_rate, 0.0);  // sqrt(2 D:D) of D = 0
  EXPECT_TRUE(std::isnan(still.flow_type));
  Eigen::Matrix2d nan_gradient = Eigen::Matrix2d::Zero();
  nan_gradient(0, 1) = std::nan("");
  const FlowType undefined = classifyFlow(nan_gradient);
  EXPECT_TRUE(std::isnan(undefined.shear_rate));
  EXPECT_TRUE(std::isnan(undefined.flow_type));
}

TEST(FlowType, CompressibleFlowHasTracelessGAndScaledDilation) {
  const double g = 0.9;
  const double dilation = 0.05;  // adds dilation * I, so div v = 2 dilation
  for (double angle : kAngles) {
    const Eigen::Matrix2d grad_v = canonicalFlow(0.25, g, angle) + dilation * Eigen::Matrix2d::Identity();
    const FlowType flow = classifyFlow(grad_v);
    EXPECT_NEAR(flow.traceless_gradient.trace(), 0.0, 1e-15);
    EXPECT_NEAR(flow.divergence, 2.0 * dilation, 1e-14);
    // An isotropic part does not change D: gdot = (1 + psi) g = 1.25 g.
    EXPECT_NEAR(flow.shear_rate, 1.25 * g, 1e-12);
    EXPECT_NEAR(flow.scaled_dilation, 2.0 * dilation / (1.25 * g), 1e-12);
    EXPECT_NEAR(flow.flow_type, 0.25, 1e-12);
  }
}

TEST(FlowType, PaperEigenvalueFormulaMatchesEigenSolver) {
  Eigen::Matrix2d q;
  q << 0.0, 1.0, -1.0, 0.0;
  const std::vector<Eigen::Vector3d> abc = {{0.3, -1.2, 0.4}, {-2.0, 0.1, 0.1}, {0.0, 1.0, -1.0},
                                            {1.5, 0.7, 2.2}, {0.0, 0.0, 3.0}};
  for (const Eigen::Vector3d& p : abc) {
    Eigen::Matrix2d g;
    g << p(0), p(1), p(2), -p(0);
    const rheology::RotatedGradientEigenvalues paper = rheology::rotatedGradientEigenvalues(g);
    // The general (non-symmetric) solver: it must find the same real pair for Q G.
    const Eigen::EigenSolver<Eigen::Matrix2d> solver(q * g);
    const Eigen::Vector2cd values = solver.eigenvalues();
    EXPECT_NEAR(values(0).imag(), 0.0, 1e-12);
    EXPECT_NEAR(values(1).imag(), 0.0, 1e-12);
    EXPECT_NEAR(paper.lambda1, std::max(values(0).real(), values(1).real()), 1e-12);
    EXPECT_NEAR(paper.lambda2, std::min(values(0).real(), values(1).real()), 1e-12);
    // lambda1 - lambda2 = gdot and lambda1 + lambda2 = omega (header).
    const FlowType flow = classifyFlow(g);
    EXPECT_NEAR(paper.lambda1 - paper.lambda2, flow.shear_rate, 1e-12);
    EXPECT_NEAR(paper.lambda1 + paper.lambda2, flow.vorticity, 1e-12);
  }
}

}  // namespace
