#include "rheology/flow_type.hpp"

#include <cmath>
#include <limits>

namespace rheology {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A shear rate this small relative to |grad v| is rounding noise of a pure rotation.
constexpr double kRoundingLevel = 1e-12;

FlowType undefinedFlow() {
  FlowType flow;
  flow.divergence = flow.shear_rate = flow.vorticity = kNaN;
  flow.scaled_dilation = flow.flow_type = kNaN;
  flow.eigenvalues = {kNaN, kNaN};
  flow.traceless_gradient.setConstant(kNaN);
  flow.deformation_rate.setConstant(kNaN);
  flow.k1.setConstant(kNaN);
  flow.k2.setConstant(kNaN);
  return flow;
}

}  // namespace

Eigen::Matrix2d tracelessGradient(const Eigen::Matrix2d& velocity_gradient) {
  // Built from a = (g_xx - g_yy)/2 so that tr G = 0 holds exactly in floating point.
  const double a = 0.5 * (velocity_gradient(0, 0) - velocity_gradient(1, 1));
  Eigen::Matrix2d g;
  g << a, velocity_gradient(0, 1), velocity_gradient(1, 0), -a;
  return g;
}

RotatedGradientEigenvalues rotatedGradientEigenvalues(const Eigen::Matrix2d& traceless_gradient) {
  const double a = traceless_gradient(0, 0);
  const double b = traceless_gradient(0, 1);
  const double c = traceless_gradient(1, 0);
  const double root = std::sqrt(0.25 * (c + b) * (c + b) + a * a);
  return {0.5 * (c - b) + root, 0.5 * (c - b) - root};
}

FlowType classifyFlow(const Eigen::Matrix2d& velocity_gradient) {
  if (!velocity_gradient.allFinite()) return undefinedFlow();

  FlowType flow;
  flow.divergence = velocity_gradient.trace();
  flow.traceless_gradient = tracelessGradient(velocity_gradient);
  const Eigen::Matrix2d& g = flow.traceless_gradient;
  flow.deformation_rate = 0.5 * (g + g.transpose());
  flow.shear_rate = std::sqrt(2.0 * flow.deformation_rate.cwiseProduct(flow.deformation_rate).sum());
  flow.vorticity = g(1, 0) - g(0, 1);
  flow.eigenvalues = rotatedGradientEigenvalues(g);

  const double abs_vorticity = std::abs(flow.vorticity);
  const double scale = flow.shear_rate + abs_vorticity;
  flow.flow_type = scale > 0.0 ? (flow.shear_rate - abs_vorticity) / scale : kNaN;

  // D = 0 (to rounding, relative to the gradient's size): G' = (omega/2) I has a double
  // eigenvalue and every direction is an eigenvector, so no frame exists.
  const double gradient_size = velocity_gradient.cwiseAbs().maxCoeff();
  if (!(flow.shear_rate > kRoundingLevel * gradient_size)) {
    flow.scaled_dilation = kNaN;
    flow.k1.setConstant(kNaN);
    flow.k2.setConstant(kNaN);
    return flow;
  }
  flow.scaled_dilation = std::abs(flow.divergence) / flow.shear_rate;

  Eigen::Matrix2d q;
  q << 0.0, 1.0, -1.0, 0.0;
  // Q G is symmetric for a traceless G; symmetrise only to remove rounding.
  const Eigen::Matrix2d rotated = q * g;
  const Eigen::Matrix2d rotated_sym = 0.5 * (rotated + rotated.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(rotated_sym);
  // Eigen sorts ascending: column 1 belongs to lambda1, column 0 to lambda2.
  const Eigen::Vector2d e1 = solver.eigenvectors().col(1).normalized();
  const Eigen::Vector2d e2 = solver.eigenvectors().col(0).normalized();
  // k1: the eigenvalue of smaller magnitude (see header); |lambda1| <= |lambda2| iff omega <= 0.
  flow.k1 = flow.vorticity <= 0.0 ? e1 : e2;
  flow.k2 = flow.vorticity <= 0.0 ? e2 : e1;
  if (flow.k1.dot(flow.deformation_rate * flow.k2) < 0.0) flow.k2 = -flow.k2;
  return flow;
}

}  // namespace rheology
