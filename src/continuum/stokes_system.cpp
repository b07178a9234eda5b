#include "continuum/stokes_system.hpp"

#include <Eigen/Sparse>
#include <Eigen/UmfPackSupport>
#include <cmath>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>

namespace continuum {

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// Unknown numbering: u faces, then v faces, then cell pressures, then Q (free surface only),
// then lambda (no wall holds u: see the drift constraint below).
struct Numbering {
  const MacGrid& g;
  bool free_surface;
  int u(int i, int j) const { return static_cast<int>(g.uFace(i, j)); }
  int v(int i, int j) const { return static_cast<int>(g.cellCount() + g.vFace(i, j)); }
  int p(int i, int j) const { return static_cast<int>(g.cellCount() + g.vFaceCount() + g.cell(i, j)); }
  int q() const { return static_cast<int>(2 * g.cellCount() + g.vFaceCount()); }
  int lambda() const { return q() + (free_surface ? 1 : 0); }
};

// eta on node (x_i, y_j): harmonic mean of the adjacent cells (two on the base and the
// top). Harmonic, because a shear stress continuous across a viscosity jump is carried by
// the cells in series: a layered channel is then exact, and stiff dead zones do not leak
// their viscosity into the flowing cells beside them.
double nodeViscosity(const MacGrid& g, const std::vector<double>& eta, int i, int j) {
  const int w = g.west(i);
  auto harmonic2 = [](double a, double b) { return 2.0 / (1.0 / a + 1.0 / b); };
  if (j == 0) return harmonic2(eta[g.cell(w, 0)], eta[g.cell(i, 0)]);
  if (j == g.ny) return harmonic2(eta[g.cell(w, g.ny - 1)], eta[g.cell(i, g.ny - 1)]);
  return 4.0 / (1.0 / eta[g.cell(w, j - 1)] + 1.0 / eta[g.cell(i, j - 1)] + 1.0 / eta[g.cell(w, j)] +
                1.0 / eta[g.cell(i, j)]);
}

// The part f of u(i, 0) sheared between the base node i and the face above it: 1 on a
// no-slip wall, 0 on a free-slip wall or the open slot, the domain's f on a sliding wall.
double wallShearFraction(const MacDomain& d, int i) {
  switch (d.base_nodes[i]) {
    case BaseCondition::kNoSlipWall: return 1.0;
    case BaseCondition::kSlipWall: return d.base_shear_fraction[i];
    default: return 0.0;
  }
}

// tau_xy on node (i, j) as a linear form in the unknowns: sum coef * x (+ nothing: walls are at rest).
void addNodeShear(const MacDomain& d, const Numbering& num, double eta_node, int i, int j,
                  std::vector<std::pair<int, double>>* form) {
  const MacGrid& g = d.grid;
  if (j == 0) {
    const double f = wallShearFraction(d, i);
    if (f > 0.0) form->push_back({num.u(i, 0), f * eta_node / (0.5 * g.dy)});
    return;  // open or free slip: tau_xy = 0
  }
  if (j == g.ny) {
    if (d.top == TopCondition::kNoSlipWall) form->push_back({num.u(i, g.ny - 1), -eta_node / (0.5 * g.dy)});
    return;  // free surface: tau_xy = 0
  }
  form->push_back({num.u(i, j), eta_node / g.dy});
  form->push_back({num.u(i, j - 1), -eta_node / g.dy});
  form->push_back({num.v(i, j), eta_node / g.dx});
  form->push_back({num.v(g.west(i), j), -eta_node / g.dx});
}

void requireSize(std::size_t actual, std::size_t expected, const std::string& name) {
  if (actual == expected) return;
  std::ostringstream message;
  message << "stokes problem: " << name << " has " << actual << " entries, the grid needs " << expected;
  throw std::invalid_argument(message.str());
}

}  // namespace

StokesSolution solveStokes(const StokesProblem& problem) {
  const MacDomain& d = problem.domain;
  const MacGrid& g = d.grid;
  if (g.nx < 1 || g.ny < 2 || !(g.dx > 0.0) || !(g.dy > 0.0)) {
    throw std::invalid_argument("stokes problem: grid needs nx >= 1, ny >= 2, dx > 0, dy > 0 (nx = " +
                                std::to_string(g.nx) + ", ny = " + std::to_string(g.ny) + ")");
  }
  requireSize(d.base_faces.size(), g.nx, "base_faces");
  requireSize(d.base_nodes.size(), g.nx, "base_nodes");
  for (BaseCondition c : d.base_nodes)
    if (c == BaseCondition::kSlipWall) requireSize(d.base_shear_fraction.size(), g.nx, "base_shear_fraction");
  requireSize(problem.viscosity.size(), g.cellCount(), "viscosity");
  requireSize(problem.density.size(), g.cellCount(), "density");
  const bool inertia = !problem.advecting_u.empty();
  if (inertia) {
    requireSize(problem.advecting_u.size(), g.cellCount(), "advecting_u");
    requireSize(problem.advecting_v.size(), g.vFaceCount(), "advecting_v");
  }
  bool any_open = false;
  for (BaseCondition c : d.base_faces) any_open = any_open || c == BaseCondition::kOpen;
  const bool free_surface = d.top == TopCondition::kFreeSurfaceInflow;
  if (free_surface && !any_open) {
    throw std::invalid_argument("stokes problem: a free surface with inflow needs an open base face");
  }

  // Periodic in x with no no-slip wall anywhere (a sliding wall may hold almost nothing), a uniform u is a rigid drift that no
  // stress resists: the mean of u is then held at zero by a uniform force lambda on every
  // u face (lambda = 0 when the forcing has no net x component, as in the bin).
  bool any_no_slip = d.top == TopCondition::kNoSlipWall;
  for (BaseCondition c : d.base_nodes) any_no_slip = any_no_slip || c == BaseCondition::kNoSlipWall;
  const bool drift_constraint = !any_no_slip;
  const Numbering num{g, free_surface};
  const int n_unknowns = num.lambda() + (drift_constraint ? 1 : 0);
  const std::vector<double>& eta = problem.viscosity;
  const std::vector<double>& rho = problem.density;
  Triplets t;
  t.reserve(static_cast<std::size_t>(n_unknowns) * 12);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n_unknowns);
  std::vector<std::pair<int, double>> form;
  auto add_form = [&](int row, double factor) {
    for (const auto& [col, coef] : form) t.emplace_back(row, col, factor * coef);
  };
  // conserve_mass: the viscous normal stress loses its trace, tau_xx += -eta div v (and
  // tau_yy), so `factor * eta div v` of cell (i, j) is added to a row.
  const bool compressible = problem.conserve_mass;
  auto add_divergence = [&](int row, int i, int j, double factor) {
    const double c = factor * eta[g.cell(i, j)];
    t.emplace_back(row, num.u(g.east(i), j), c / g.dx);
    t.emplace_back(row, num.u(i, j), -c / g.dx);
    t.emplace_back(row, num.v(i, j + 1), c / g.dy);
    t.emplace_back(row, num.v(i, j), -c / g.dy);
  };

  // x-momentum on u(i, j): -d(tau_xx)/dx - d(tau_xy)/dy + dP/dx + rho phi a.grad u = rho phi g_x.
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const int row = num.u(i, j);
      const int w = g.west(i), e = g.east(i);
      const double eta_e = eta[g.cell(i, j)], eta_w = eta[g.cell(w, j)];
      // tau_xx(cell i) = 2 eta (u(e) - u(i))/dx, tau_xx(cell w) = 2 eta (u(i) - u(w))/dx.
      t.emplace_back(row, num.u(e, j), -2.0 * eta_e / (g.dx * g.dx));
      t.emplace_back(row, num.u(i, j), 2.0 * (eta_e + eta_w) / (g.dx * g.dx));
      t.emplace_back(row, num.u(w, j), -2.0 * eta_w / (g.dx * g.dx));
      if (compressible) {  // -d(tau_xx)/dx gains +d(eta div v)/dx
        add_divergence(row, i, j, 1.0 / g.dx);
        add_divergence(row, w, j, -1.0 / g.dx);
      }
      form.clear();
      addNodeShear(d, num, nodeViscosity(g, eta, i, j + 1), i, j + 1, &form);
      add_form(row, -1.0 / g.dy);
      form.clear();
      addNodeShear(d, num, nodeViscosity(g, eta, i, j), i, j, &form);
      add_form(row, 1.0 / g.dy);
      t.emplace_back(row, num.p(i, j), 1.0 / g.dx);
      t.emplace_back(row, num.p(w, j), -1.0 / g.dx);
      const double rho_face = 0.5 * (rho[g.cell(i, j)] + rho[g.cell(w, j)]);
      rhs[row] = rho_face * problem.body_x;
      if (drift_constraint) {
        t.emplace_back(row, num.lambda(), -1.0);
        t.emplace_back(num.lambda(), row, 1.0 / static_cast<double>(g.cellCount()));
      }
      if (!inertia) continue;
      const double a_x = problem.advecting_u[g.uFace(i, j)];
      const double a_y = 0.25 * (problem.advecting_v[g.vFace(w, j)] + problem.advecting_v[g.vFace(i, j)] +
                                 problem.advecting_v[g.vFace(w, j + 1)] + problem.advecting_v[g.vFace(i, j + 1)]);
      const double cx = rho_face * a_x / g.dx, cy = rho_face * a_y / g.dy;
      if (a_x > 0.0) {
        t.emplace_back(row, num.u(i, j), cx);
        t.emplace_back(row, num.u(w, j), -cx);
      } else {
        t.emplace_back(row, num.u(e, j), cx);
        t.emplace_back(row, num.u(i, j), -cx);
      }
      // Upwind in y; beyond a wall the ghost value is -u (no slip), beyond an open or
      // free-slip base or the free surface it is u (no gradient).
      if (a_y > 0.0) {
        if (j > 0) {
          t.emplace_back(row, num.u(i, j), cy);
          t.emplace_back(row, num.u(i, j - 1), -cy);
        } else if (wallShearFraction(d, i) > 0.0) {  // ghost (1 - 2f) u: -u on a no-slip wall
          t.emplace_back(row, num.u(i, j), 2.0 * wallShearFraction(d, i) * cy);
        }
      } else {
        if (j < g.ny - 1) {
          t.emplace_back(row, num.u(i, j + 1), cy);
          t.emplace_back(row, num.u(i, j), -cy);
        } else if (d.top == TopCondition::kNoSlipWall) {
          t.emplace_back(row, num.u(i, j), -2.0 * cy);
        }
      }
    }
  }

  // v faces: boundary rows on j = 0 and j = ny, y-momentum inside.
  for (int i = 0; i < g.nx; ++i) {
    const int row = num.v(i, 0);
    if (d.base_faces[i] == BaseCondition::kOpen) {
      // sigma_yy(base) = (3 P(i,0) - P(i,1))/2 - 2 eta (v(i,1) - v(i,0))/dy = 0.
      const double eta_c = eta[g.cell(i, 0)];
      t.emplace_back(row, num.p(i, 0), 1.5);
      t.emplace_back(row, num.p(i, 1), -0.5);
      t.emplace_back(row, num.v(i, 1), -2.0 * eta_c / g.dy);
      t.emplace_back(row, num.v(i, 0), 2.0 * eta_c / g.dy);
      if (compressible) add_divergence(row, i, 0, 1.0);  // sigma_yy gains + eta div v
    } else {
      t.emplace_back(row, row, 1.0);
    }
    const int top = num.v(i, g.ny);
    t.emplace_back(top, top, 1.0);
    if (free_surface) t.emplace_back(top, num.q(), 1.0 / g.width());  // v = -Q/W
  }
  for (int j = 1; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const int row = num.v(i, j);
      const int w = g.west(i), e = g.east(i);
      const double eta_n = eta[g.cell(i, j)], eta_s = eta[g.cell(i, j - 1)];
      // tau_yy(cell j) = 2 eta (v(j+1) - v(j))/dy, tau_yy(cell j-1) = 2 eta (v(j) - v(j-1))/dy.
      t.emplace_back(row, num.v(i, j + 1), -2.0 * eta_n / (g.dy * g.dy));
      t.emplace_back(row, num.v(i, j), 2.0 * (eta_n + eta_s) / (g.dy * g.dy));
      t.emplace_back(row, num.v(i, j - 1), -2.0 * eta_s / (g.dy * g.dy));
      if (compressible) {
        add_divergence(row, i, j, 1.0 / g.dy);
        add_divergence(row, i, j - 1, -1.0 / g.dy);
      }
      form.clear();
      addNodeShear(d, num, nodeViscosity(g, eta, e, j), e, j, &form);
      add_form(row, -1.0 / g.dx);
      form.clear();
      addNodeShear(d, num, nodeViscosity(g, eta, i, j), i, j, &form);
      add_form(row, 1.0 / g.dx);
      t.emplace_back(row, num.p(i, j), 1.0 / g.dy);
      t.emplace_back(row, num.p(i, j - 1), -1.0 / g.dy);
      const double rho_face = 0.5 * (rho[g.cell(i, j)] + rho[g.cell(i, j - 1)]);
      rhs[row] = rho_face * problem.body_y;
      if (!inertia) continue;
      const double a_y = problem.advecting_v[g.vFace(i, j)];
      const double a_x = 0.25 * (problem.advecting_u[g.uFace(i, j - 1)] + problem.advecting_u[g.uFace(e, j - 1)] +
                                 problem.advecting_u[g.uFace(i, j)] + problem.advecting_u[g.uFace(e, j)]);
      const double cx = rho_face * a_x / g.dx, cy = rho_face * a_y / g.dy;
      if (a_y > 0.0) {
        t.emplace_back(row, num.v(i, j), cy);
        t.emplace_back(row, num.v(i, j - 1), -cy);
      } else {
        t.emplace_back(row, num.v(i, j + 1), cy);
        t.emplace_back(row, num.v(i, j), -cy);
      }
      if (a_x > 0.0) {
        t.emplace_back(row, num.v(i, j), cx);
        t.emplace_back(row, num.v(w, j), -cx);
      } else {
        t.emplace_back(row, num.v(e, j), cx);
        t.emplace_back(row, num.v(i, j), -cx);
      }
    }
  }

  // Continuity per cell; without an open boundary P is fixed up to a constant, so the
  // (redundant) continuity row of cell (0, 0) pins P(0, 0) = 0 instead.
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const int row = num.p(i, j);
      if (!any_open && i == 0 && j == 0) {
        t.emplace_back(row, num.p(0, 0), 1.0);
        continue;
      }
      // div v, or conserving mass div(rho phi v) / (rho phi of the cell), so that the row
      // keeps div v's scale: a face's coefficient 1/h or (rho phi of the face)/(rho phi of the cell h)
      const double rho_c = rho[g.cell(i, j)];
      auto face = [&](double rho_face, double h) { return compressible ? rho_face / (rho_c * h) : 1.0 / h; };
      const double rho_e = 0.5 * (rho_c + rho[g.cell(g.east(i), j)]), rho_w = 0.5 * (rho_c + rho[g.cell(g.west(i), j)]);
      const double rho_n = j + 1 < g.ny ? 0.5 * (rho_c + rho[g.cell(i, j + 1)]) : rho_c;
      const double rho_s = j > 0 ? 0.5 * (rho_c + rho[g.cell(i, j - 1)]) : rho_c;
      t.emplace_back(row, num.u(g.east(i), j), face(rho_e, g.dx));
      t.emplace_back(row, num.u(i, j), -face(rho_w, g.dx));
      t.emplace_back(row, num.v(i, j + 1), face(rho_n, g.dy));
      t.emplace_back(row, num.v(i, j), -face(rho_s, g.dy));
    }
  }

  // Free surface: mean normal traction zero, sum_i [(3 P(i,ny-1) - P(i,ny-2))/2
  //   - 2 eta (v(i,ny) - v(i,ny-1))/dy] = 0 (divided by nx).
  if (free_surface) {
    const int row = num.q();
    const double scale = 1.0 / g.nx;
    for (int i = 0; i < g.nx; ++i) {
      const double eta_c = eta[g.cell(i, g.ny - 1)];
      t.emplace_back(row, num.p(i, g.ny - 1), 1.5 * scale);
      t.emplace_back(row, num.p(i, g.ny - 2), -0.5 * scale);
      t.emplace_back(row, num.v(i, g.ny), -2.0 * eta_c / g.dy * scale);
      t.emplace_back(row, num.v(i, g.ny - 1), 2.0 * eta_c / g.dy * scale);
      if (compressible) add_divergence(row, i, g.ny - 1, scale);
    }
  }

  Eigen::SparseMatrix<double> a(n_unknowns, n_unknowns);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  // UMFPACK (SuiteSparse, which Ceres brings): ~10x Eigen's SparseLU on this saddle point.
  Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu;
  lu.umfpackControl()(UMFPACK_STRATEGY) = UMFPACK_STRATEGY_SYMMETRIC;  // the saddle point's pattern is symmetric
  // Nested dissection: AMD's ordering loses most of its worth to the off-diagonal pivots the
  // zero pressure block forces (measured: 3x the factorisation time at dx = 0.5 and 0.25).
  lu.umfpackControl()(UMFPACK_ORDERING) = UMFPACK_ORDERING_METIS;
  {  // METIS keeps its random state in globals: one ordering at a time, so that solves on
     // several threads order (and so round) exactly as a lone solve does.
    static std::mutex ordering;
    const std::lock_guard<std::mutex> lock(ordering);
    lu.analyzePattern(a);
  }
  lu.factorize(a);
  if (lu.info() != Eigen::Success) {
    throw std::runtime_error("stokes problem: the LU factorisation failed on the " + std::to_string(g.nx) + " x " +
                             std::to_string(g.ny) + " grid (singular system)");
  }
  const Eigen::VectorXd x = lu.solve(rhs);
  if (lu.info() != Eigen::Success || !x.allFinite()) {
    throw std::runtime_error("stokes problem: the LU solve failed on the " + std::to_string(g.nx) + " x " +
                             std::to_string(g.ny) + " grid");
  }

  StokesSolution s;
  s.u.assign(x.data(), x.data() + g.cellCount());
  s.v.assign(x.data() + g.cellCount(), x.data() + g.cellCount() + g.vFaceCount());
  s.pressure.assign(x.data() + num.p(0, 0), x.data() + num.p(0, 0) + g.cellCount());
  s.inflow_rate = free_surface ? x[num.q()] : 0.0;
  return s;
}

std::vector<double> cellShearRate(const MacDomain& d, const std::vector<double>& u,
                                  const std::vector<double>& v) {
  const MacGrid& g = d.grid;
  requireSize(u.size(), g.cellCount(), "u");
  requireSize(v.size(), g.vFaceCount(), "v");
  // du/dy + dv/dx on node (i, j) under the solver's boundary conditions.
  auto node_shear = [&](int i, int j) {
    if (j == 0) {
      return wallShearFraction(d, i) * u[g.uFace(i, 0)] / (0.5 * g.dy);
    }
    if (j == g.ny) {
      return d.top == TopCondition::kNoSlipWall ? -u[g.uFace(i, g.ny - 1)] / (0.5 * g.dy) : 0.0;
    }
    return (u[g.uFace(i, j)] - u[g.uFace(i, j - 1)]) / g.dy +
           (v[g.vFace(i, j)] - v[g.vFace(g.west(i), j)]) / g.dx;
  };
  std::vector<double> rate(g.cellCount());
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const int e = g.east(i);
      const double dudx = (u[g.uFace(e, j)] - u[g.uFace(i, j)]) / g.dx;
      const double dvdy = (v[g.vFace(i, j + 1)] - v[g.vFace(i, j)]) / g.dy;
      const double dxx = 0.5 * (dudx - dvdy), dyy = -dxx;  // the deviator
      double shear2 = 0.0;
      for (int dj = 0; dj <= 1; ++dj) {
        for (int ii : {i, e}) shear2 += 0.25 * std::pow(node_shear(ii, j + dj), 2);
      }
      const double dxy2 = 0.25 * shear2;  // D_xy = (du/dy + dv/dx)/2
      rate[g.cell(i, j)] = std::sqrt(2.0 * (dxx * dxx + dyy * dyy + 2.0 * dxy2));
    }
  }
  return rate;
}

}  // namespace continuum
