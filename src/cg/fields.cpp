#include "cg/fields.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "cg/moments.hpp"

namespace cg {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// sum w C_i C_k for one box (header formula), w = 1 or m by the slot choice.
void weightedFluctuation(const double* box, std::size_t w0, std::size_t wc, std::size_t wcc,
                         std::size_t wd, std::size_t wdc, std::size_t wdd, const double v[3],
                         const double A[9], double out[9]) {
  double a[3], B[9], D[9], AWdd[9];
  for (int i = 0; i < 3; ++i) {
    a[i] = 0.0;
    for (int j = 0; j < 3; ++j) a[i] += A[3 * i + j] * box[wd + j];
    for (int k = 0; k < 3; ++k) {
      B[3 * i + k] = 0.0;
      AWdd[3 * i + k] = 0.0;
      for (int j = 0; j < 3; ++j) {
        B[3 * i + k] += A[3 * i + j] * box[wdc + 3 * j + k];
        AWdd[3 * i + k] += A[3 * i + j] * box[wdd + 3 * j + k];
      }
    }
  }
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      D[3 * i + k] = 0.0;
      for (int l = 0; l < 3; ++l) D[3 * i + k] += AWdd[3 * i + l] * A[3 * k + l];
    }
  const double W = box[w0];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      out[3 * i + k] = box[wcc + 3 * i + k] - v[i] * box[wc + k] - box[wc + i] * v[k] +
                       W * v[i] * v[k] - B[3 * k + i] - B[3 * i + k] + v[i] * a[k] +
                       a[i] * v[k] + D[3 * i + k];
}

bool finiteVelocity(const std::vector<double>& velocity, std::size_t box) {
  return std::isfinite(velocity[3 * box]);
}

// dv/dx_a at box (ix, iy, iz) into column a of grad (9 values, row-major).
void axisDerivative(const BoxGrid& grid, const std::vector<double>& velocity, int a,
                    const std::size_t at[3], double* grad) {
  const GridAxis& g = grid.axis(a);
  if (g.count == 1) {
    for (int i = 0; i < 3; ++i) grad[3 * i + a] = 0.0;
    return;
  }
  auto neighbour = [&](long long step, std::size_t& box) {
    long long idx[3] = {static_cast<long long>(at[0]), static_cast<long long>(at[1]),
                        static_cast<long long>(at[2])};
    const long long n = static_cast<long long>(g.count);
    idx[a] += step;
    if (g.periodic) idx[a] = ((idx[a] % n) + n) % n;
    if (idx[a] < 0 || idx[a] >= n) return false;
    box = grid.index(static_cast<std::size_t>(idx[0]), static_cast<std::size_t>(idx[1]),
                     static_cast<std::size_t>(idx[2]));
    return finiteVelocity(velocity, box);
  };
  const std::size_t here = grid.index(at[0], at[1], at[2]);
  std::size_t plus = 0, minus = 0;
  const bool has_plus = neighbour(+1, plus);
  const bool has_minus = neighbour(-1, minus);
  for (int i = 0; i < 3; ++i) {
    double d = kNaN;
    if (has_plus && has_minus) {
      d = (velocity[3 * plus + i] - velocity[3 * minus + i]) / (2.0 * g.spacing);
    } else if (has_plus) {
      d = (velocity[3 * plus + i] - velocity[3 * here + i]) / g.spacing;
    } else if (has_minus) {
      d = (velocity[3 * here + i] - velocity[3 * minus + i]) / g.spacing;
    }
    grad[3 * i + a] = d;
  }
}

}  // namespace

std::vector<FieldView> fieldViews(const Fields& f) {
  return {
      {"number_density", {}, &f.number_density},
      {"phi", {}, &f.phi},
      {"velocity", {3}, &f.velocity},
      {"grad_v", {3, 3}, &f.grad_v},
      {"div_v", {}, &f.div_v},
      {"fluctuation", {3, 3}, &f.fluctuation},
      {"stress_collisional", {3, 3}, &f.stress_collisional},
      {"stress_streaming", {3, 3}, &f.stress_streaming},
      {"stress", {3, 3}, &f.stress},
  };
}

Fields computeFields(const BoxGrid& grid, const std::vector<double>& moments, double samples) {
  const std::size_t boxes = grid.boxCount();
  if (moments.size() != boxes * moment::kPerBox)
    throw std::invalid_argument("computeFields: moments has " + std::to_string(moments.size()) +
                                " values, the grid needs " +
                                std::to_string(boxes * moment::kPerBox) + " (boxes x K)");
  Fields f;
  f.nx = grid.x().count;
  f.ny = grid.y().count;
  f.nz = grid.z().count;
  f.number_density.assign(boxes, kNaN);
  f.phi.assign(boxes, kNaN);
  f.velocity.assign(3 * boxes, kNaN);
  f.grad_v.assign(9 * boxes, kNaN);
  f.div_v.assign(boxes, kNaN);
  f.fluctuation.assign(9 * boxes, kNaN);
  f.stress_collisional.assign(9 * boxes, kNaN);
  f.stress_streaming.assign(9 * boxes, kNaN);
  f.stress.assign(9 * boxes, kNaN);
  if (!(samples > 0.0)) return f;

  const double volume_time = samples * grid.boxVolume();  // S V_b
  for (std::size_t b = 0; b < boxes; ++b) {
    const double* box = &moments[b * moment::kPerBox];
    const double N = box[moment::kCount];
    f.number_density[b] = N / volume_time;
    f.phi[b] = box[moment::kVolume] / volume_time;
    for (int k = 0; k < 9; ++k)
      f.stress_collisional[9 * b + k] = box[moment::kForceBranch + k] / volume_time;
    if (N > 0.0)
      for (int i = 0; i < 3; ++i) f.velocity[3 * b + i] = box[moment::kVelocity + i] / N;
  }

  for (std::size_t iz = 0; iz < f.nz; ++iz)
    for (std::size_t iy = 0; iy < f.ny; ++iy)
      for (std::size_t ix = 0; ix < f.nx; ++ix) {
        const std::size_t b = grid.index(ix, iy, iz);
        if (!finiteVelocity(f.velocity, b)) continue;
        const std::size_t at[3] = {ix, iy, iz};
        double* A = &f.grad_v[9 * b];
        for (int a = 0; a < 3; ++a) axisDerivative(grid, f.velocity, a, at, A);
        f.div_v[b] = A[0] + A[4] + A[8];

        const double* box = &moments[b * moment::kPerBox];
        const double* v = &f.velocity[3 * b];
        double number[9], mass[9];
        weightedFluctuation(box, moment::kCount, moment::kVelocity, moment::kVelocityVelocity,
                            moment::kOffset, moment::kOffsetVelocity, moment::kOffsetOffset, v, A,
                            number);
        weightedFluctuation(box, moment::kMass, moment::kMassVelocity,
                            moment::kMassVelocityVelocity, moment::kMassOffset,
                            moment::kMassOffsetVelocity, moment::kMassOffsetOffset, v, A, mass);
        const double N = box[moment::kCount];
        for (int k = 0; k < 9; ++k) {
          f.fluctuation[9 * b + k] = number[k] / N;
          f.stress_streaming[9 * b + k] = mass[k] / volume_time;
          f.stress[9 * b + k] = f.stress_collisional[9 * b + k] + f.stress_streaming[9 * b + k];
        }
      }
  return f;
}

std::vector<double> sumOverZ(const BoxGrid& grid, const std::vector<double>& moments) {
  const std::size_t plane = grid.x().count * grid.y().count;
  if (moments.size() != grid.boxCount() * moment::kPerBox)
    throw std::invalid_argument("sumOverZ: moments has " + std::to_string(moments.size()) +
                                " values, the grid needs " +
                                std::to_string(grid.boxCount() * moment::kPerBox));
  std::vector<double> summed(plane * moment::kPerBox, 0.0);
  for (std::size_t iz = 0; iz < grid.z().count; ++iz)
    for (std::size_t k = 0; k < plane * moment::kPerBox; ++k)
      summed[k] += moments[iz * plane * moment::kPerBox + k];
  return summed;
}

}  // namespace cg
