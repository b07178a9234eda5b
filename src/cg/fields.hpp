// Coarse-grained fields from pooled box moments (paper Sec. II; doc/DESIGN.md Sec. 4).
//
// With S samples, box volume V_b and the moment sums of cg/moments.hpp:
//   n = N / (S V_b),  phi = sum V_j / (S V_b)                (doc/DESIGN.md typo 2),
//   v = sum c / N                                            (number average),
//   (grad v)_ij = dv_i/dx_j by central differences between neighbouring boxes,
//     one-sided where a neighbour is missing (bounded edge or empty box),
//     periodic wrap on periodic axes, zero along an axis with a single box
//     (the z-averaged grid: z-derivatives vanish),      (doc/DESIGN.md typo 5)
//   C = c - v' with v' = v + (grad v) dr, dr = r - r_b         (Artoni & Richard),
//   <C_i C_k> = (1/N) sum C_i C_k,  u_i = sqrt(<C_i C_i>),
//   sigma_s = (1/(S V_b)) sum m C (x) C,
//   sigma_c = (1/(S V_b)) sum_contacts f_ij (x) (r_i - r_j),
//   sigma = sigma_c + sigma_s   (compressive-positive).
// sum C_i C_k is expanded exactly in the moments because C is linear in c and dr:
//   sum w C_i C_k = W_cc,ik - v_i W_c,k - W_c,i v_k + W v_i v_k - B_ki - B_ik
//                   + v_i a_k + a_i v_k + D_ik,
//   a = A W_dr, B = A W_dr(x)c, D = A W_dr(x)dr A^T, A = grad v, w = 1 or m.
// Empty boxes (N = 0): n = phi = 0 and sigma_c is the contact sum as usual, but
// v, grad v, div v, <CC>, sigma_s and sigma are NaN. A derivative along an axis
// is also NaN where neither neighbour along it has particles (and then so are
// <CC>, sigma_s, sigma of that box). Every field is NaN when S = 0.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "cg/box_grid.hpp"

namespace cg {

struct Fields {
  std::size_t nx = 0, ny = 0, nz = 0;   // per box, row-major [z][y][x] then components
  std::vector<double> number_density;   // [boxes]
  std::vector<double> phi;              // [boxes]
  std::vector<double> velocity;         // [boxes, 3]
  std::vector<double> grad_v;           // [boxes, 3, 3], (grad v)_ij = dv_i/dx_j
  std::vector<double> div_v;            // [boxes]
  std::vector<double> fluctuation;      // [boxes, 3, 3], <C_i C_j>
  std::vector<double> stress_collisional;  // [boxes, 3, 3]
  std::vector<double> stress_streaming;    // [boxes, 3, 3]
  std::vector<double> stress;              // [boxes, 3, 3]
};

// A field by its file name, its per-box component shape ({} scalar, {3}, {3, 3})
// and its values; lists every member of Fields, in a fixed order.
struct FieldView {
  std::string name;
  std::vector<std::size_t> components;
  const std::vector<double>* values;
};
std::vector<FieldView> fieldViews(const Fields& fields);

// Fields of `moments` ([boxes, K] sums over `samples` samples) on `grid`.
// Throws std::invalid_argument if the moment array does not match the grid.
Fields computeFields(const BoxGrid& grid, const std::vector<double>& moments, double samples);

// Moments summed over the z boxes: the moments of grid.zAveraged(). Exact for
// the fields because the z-derivatives of the mean flow vanish, so the z part of
// dr (relative to each original box) never enters.
std::vector<double> sumOverZ(const BoxGrid& grid, const std::vector<double>& moments);

}  // namespace cg
