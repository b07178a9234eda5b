#include "dem/verlet.hpp"

#include <algorithm>
#include <cmath>

namespace dem {
namespace {

// One half kick of a sphere: (v, w) += (dt/2) (f/m + g, T/I). Gravity enters as an
// acceleration, so it is exact for any mass; the mask keeps it off the fixed and
// parked spheres.
inline void kick(const VerletArrays& a, double h, const Vec3& hg, std::size_t i) {
  const double m = a.mobile[i];
  const Lanes8 g{{hg.x * m, hg.y * m, hg.z * m, 0.0, 0.0, 0.0, 0.0, 0.0}};
  a.motion[i] = fma(splat(h * a.inv_mass[i], h * a.inv_inertia[i]), a.load[i], a.motion[i] + g);
}

template <int Kicks>
DriftResult kickSpendDrift(const VerletArrays& a, const VerletConstants& c, std::size_t begin, std::size_t end) {
  const double dt = c.dt, h = 0.5 * c.dt;
  const Vec3 hg = h * c.gravity;
  double lowest = 1e300, max_speed_sq = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    for (int k = 0; k < Kicks; ++k) kick(a, h, hg, i);
    a.load[i] = Lanes8{};
    const Vec3 v = a.motion[i].linear();
    a.x[i] = std::fma(dt, v.x, a.x[i]);
    a.y[i] = std::fma(dt, v.y, a.y[i]);
    a.z[i] = std::fma(dt, v.z, a.z[i]);
    const bool is_mobile = a.mobile[i] != 0.0;
    lowest = std::min(lowest, is_mobile ? a.y[i] : 1e300);
    max_speed_sq = std::max(max_speed_sq, is_mobile ? dot(v, v) : 0.0);
  }
  return DriftResult{lowest, max_speed_sq};
}

}  // namespace

void halfKicks(const VerletArrays& a, const VerletConstants& c, std::size_t begin, std::size_t end) {
  const double h = 0.5 * c.dt;
  const Vec3 hg = h * c.gravity;
  for (std::size_t i = begin; i < end; ++i) kick(a, h, hg, i);
}

DriftResult kickAndDrift(const VerletArrays& a, const VerletConstants& c, int kicks, std::size_t begin,
                         std::size_t end) {
  return kicks == 2 ? kickSpendDrift<2>(a, c, begin, end) : kickSpendDrift<1>(a, c, begin, end);
}

}  // namespace dem
