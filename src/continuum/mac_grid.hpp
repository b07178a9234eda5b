// Staggered (MAC) grid on the rectangle [x_start, x_start + nx dx) x [0, ny dy], periodic in x.
// Cell (i, j) has its centre at (x_start + (i + 1/2) dx, (j + 1/2) dy) and holds P, eta, rho phi;
// u(i, j) sits on the face x_i = x_start + i dx of row j (i = 0..nx-1, periodic);
// v(i, j) on the face y_j = j dy of column i (j = 0..ny, the base j = 0 and the top j = ny);
// shear stress tau_xy on the nodes (x_i, y_j). Boundary conditions are given per base face
// and node (a slot is a run of open faces) and for the top as a whole.
#pragma once
#include <cstddef>
#include <vector>

namespace continuum {

struct MacGrid {
  int nx = 0;
  int ny = 0;
  double dx = 1.0;
  double dy = 1.0;
  double x_start = 0.0;  // x of the u face i = 0

  double width() const { return nx * dx; }
  double height() const { return ny * dy; }
  double cellX(int i) const { return x_start + (i + 0.5) * dx; }
  double cellY(int j) const { return (j + 0.5) * dy; }
  double faceX(int i) const { return x_start + i * dx; }
  double faceY(int j) const { return j * dy; }
  int east(int i) const { return (i + 1) % nx; }
  int west(int i) const { return (i + nx - 1) % nx; }
  std::size_t cell(int i, int j) const { return static_cast<std::size_t>(j) * nx + i; }
  std::size_t uFace(int i, int j) const { return cell(i, j); }                  // [ny * nx]
  std::size_t vFace(int i, int j) const { return static_cast<std::size_t>(j) * nx + i; }  // [(ny+1) * nx]
  std::size_t cellCount() const { return static_cast<std::size_t>(nx) * ny; }
  std::size_t vFaceCount() const { return static_cast<std::size_t>(nx) * (ny + 1); }
};

// What the base y = 0 is at one v face (cell column) or one node (u face column).
enum class BaseCondition {
  kNoSlipWall,    // u = v = 0
  kFreeSlipWall,  // v = 0, tau_xy = 0
  kOpen,          // traction-free outflow: sigma . n = 0
  // v = 0 and a wall that slides: the wall velocity u_w and the u face above it, u_0, share
  // the shear so that tau_xy = eta (u_0 - u_w)/(dy/2) = beta u_w. The domain holds
  // f = (u_0 - u_w)/u_0 = beta/(beta + 2 eta/dy) per node (1: no slip, 0: free slip).
  kSlipWall,
};

enum class TopCondition {
  kNoSlipWall,  // u = v = 0 (a channel's lid)
  // Free surface fed by the re-inserted flux: v_y = -Q/W uniform, tau_xy = 0, and Q is the
  // unknown that makes the mean normal traction vanish, sum_i sigma_yy(x_i, H) = 0.
  kFreeSurfaceInflow,
};

struct MacDomain {
  MacGrid grid;
  std::vector<BaseCondition> base_faces;  // [nx], v face (i, 0)
  std::vector<BaseCondition> base_nodes;  // [nx], node (x_i, 0)
  std::vector<double> base_shear_fraction;  // [nx] f of each kSlipWall node (else unused)
  TopCondition top = TopCondition::kNoSlipWall;
};

}  // namespace continuum
