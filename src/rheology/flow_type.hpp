// Local flow type and the transformed frame of a planar flow (paper Sec. III.A,
// Eqs. G, lam1, lam2, 2dflow; doc/DESIGN.md Sec. 5, typo 5).
//
// Convention: (grad v)_ij = dv_i/dx_j, so simple shear v_x = gdot y has
// grad v = [[0, gdot], [0, 0]].
//
//   G = grad v - (div v) I/2 = [[a, b], [c, -a]]      (in-plane, traceless)
//   D = (G + G^T)/2,   gdot = sqrt(2 D:D) = 2 sqrt((b + c)^2/4 + a^2),
//   eps = |div v| / gdot,  omega = c - b (vorticity, dv_y/dx - dv_x/dy).
//   G' = Q G with Q = [[0, 1], [-1, 0]] gives G' = [[c, -a], [-a, -b]]: always
//   symmetric for a traceless G, so its eigenvalues are real and its eigenvectors
//   orthogonal (the rotation-like case has a double eigenvalue, not complex ones):
//   lambda_{1,2} = (c - b)/2 +- [(c + b)^2/4 + a^2]^{1/2}  (Eqs. lam1, lam2), so
//   lambda1 - lambda2 = gdot and lambda1 + lambda2 = omega.
//
// In the proper frame (k1, k2) of the eigenvectors of lambda1, lambda2 the gradient
// is G = Q^T Lambda = [[0, -lambda2], [lambda1, 0]]: dv_x'/dy' = -lambda2 and
// dv_y'/dx' = lambda1. The paper's form v_x' = g y', v_y' = psi g x' (g > 0,
// |psi| <= 1) needs the larger of the two on dv_x'/dy'. That is the paper's
// labelling when omega <= 0 (|lambda2| >= |lambda1|, e.g. v_x = gdot y with
// gdot > 0), giving psi = -lambda1/lambda2. When omega > 0 (the mirror side of
// the bin, or v_x = -gdot y) the paper's labelling would put the shear on
// dv_y'/dx' and give |psi| > 1, so there the roles swap: k1 is the eigenvector of
// lambda2 and psi = -lambda2/lambda1. Both cases are one formula:
//
//   psi = (gdot - |omega|) / (gdot + |omega|)
//
// simple shear (|omega| = gdot) -> 0, pure extension (omega = 0) -> 1, solid-body
// rotation (gdot = 0) -> -1. So k1 is always the eigenvector of the eigenvalue of
// smaller magnitude (the streamline direction of simple shear) and k2 that of the
// larger one (the gradient direction); the sign of k2 is chosen so that
// D_x'y' = k1.D.k2 = gdot/2 > 0, which makes the frame left-handed when omega > 0.
// The shear rate used everywhere after this is gdot = sqrt(2 D:D) = 2 D_x'y' (as
// the paper defines it); the amplitude g of Eq. 2dflow is (gdot + |omega|)/2.
//
// gdot = 0 (pure rotation or no flow; gdot below 1e-12 max|grad v| counts as 0, the
// rounding of a rotated rotation): the frame is undefined, k1, k2 and eps are NaN;
// psi is -1 for a rotation and NaN when the flow vanishes altogether.
#pragma once
#include <Eigen/Dense>

namespace rheology {

struct RotatedGradientEigenvalues {
  double lambda1 = 0.0;  // the larger eigenvalue of G' = Q G
  double lambda2 = 0.0;  // the smaller one
};

// Eqs. lam1, lam2 of the paper for a traceless G = [[a, b], [c, -a]].
RotatedGradientEigenvalues rotatedGradientEigenvalues(const Eigen::Matrix2d& traceless_gradient);

// G = grad v - (div v) I/2 (Eq. G), 2x2 in-plane.
Eigen::Matrix2d tracelessGradient(const Eigen::Matrix2d& velocity_gradient);

struct FlowType {
  double divergence = 0.0;          // div v = tr(grad v)
  double shear_rate = 0.0;          // gdot = sqrt(2 D:D)
  double vorticity = 0.0;           // omega = dv_y/dx - dv_x/dy
  double scaled_dilation = 0.0;     // eps = |div v| / gdot
  double flow_type = 0.0;           // psi in [-1, 1]
  RotatedGradientEigenvalues eigenvalues;
  Eigen::Matrix2d traceless_gradient = Eigen::Matrix2d::Zero();  // G
  Eigen::Matrix2d deformation_rate = Eigen::Matrix2d::Zero();    // D
  Eigen::Vector2d k1 = Eigen::Vector2d::Zero();  // flow direction x' (unit)
  Eigen::Vector2d k2 = Eigen::Vector2d::Zero();  // gradient direction y' (unit)
};

// velocity_gradient: the in-plane 2x2 block of grad v, (grad v)_ij = dv_i/dx_j.
FlowType classifyFlow(const Eigen::Matrix2d& velocity_gradient);

}  // namespace rheology
