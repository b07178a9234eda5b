#include "dem/verlet.hpp"

#include <algorithm>
#include <cmath>

namespace dem {
namespace {

// The arrays as local pointers with no aliasing, so that the loops vectorise
// (through a struct the compiler must reload each pointer after every store).
#define DEM_VERLET_UNALIAS(a)                                                                        \
  double *__restrict x = (a).x, *__restrict y = (a).y, *__restrict z = (a).z;                       \
  double *__restrict vx = (a).vx, *__restrict vy = (a).vy, *__restrict vz = (a).vz;                 \
  double *__restrict wx = (a).wx, *__restrict wy = (a).wy, *__restrict wz = (a).wz;                 \
  double *__restrict fx = (a).fx, *__restrict fy = (a).fy, *__restrict fz = (a).fz;                 \
  double *__restrict tx = (a).tx, *__restrict ty = (a).ty, *__restrict tz = (a).tz;                 \
  const double *__restrict inv_mass = (a).inv_mass, *__restrict inv_inertia = (a).inv_inertia;      \
  const double *__restrict mobile = (a).mobile;                                                     \
  (void)x; (void)y; (void)z

// One half kick of sphere i; gravity enters as an acceleration, so it is exact for any mass.
#define DEM_VERLET_KICK(i)                                     \
  do {                                                         \
    const double p = h * inv_mass[i], q = h * inv_inertia[i]; \
    const double m = mobile[i];                                \
    vx[i] = vx[i] + std::fma(p, fx[i], hg.x * m);              \
    vy[i] = vy[i] + std::fma(p, fy[i], hg.y * m);              \
    vz[i] = vz[i] + std::fma(p, fz[i], hg.z * m);              \
    wx[i] = std::fma(q, tx[i], wx[i]);                         \
    wy[i] = std::fma(q, ty[i], wy[i]);                         \
    wz[i] = std::fma(q, tz[i], wz[i]);                         \
  } while (false)

template <int Kicks>
DriftResult kickSpendDrift(const VerletArrays& a, const VerletConstants& c, std::size_t begin, std::size_t end) {
  DEM_VERLET_UNALIAS(a);
  const double dt = c.dt, h = 0.5 * c.dt;
  const Vec3 hg = h * c.gravity;
  double lowest = 1e300, max_speed_sq = 0.0;
#pragma omp simd reduction(max : max_speed_sq) reduction(min : lowest)
  for (std::size_t i = begin; i < end; ++i) {
    for (int k = 0; k < Kicks; ++k) DEM_VERLET_KICK(i);
    fx[i] = fy[i] = fz[i] = 0.0;
    tx[i] = ty[i] = tz[i] = 0.0;
    x[i] = std::fma(dt, vx[i], x[i]);
    y[i] = std::fma(dt, vy[i], y[i]);
    z[i] = std::fma(dt, vz[i], z[i]);
    const bool is_mobile = mobile[i] != 0.0;
    lowest = std::min(lowest, is_mobile ? y[i] : 1e300);
    const double v2 = vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i];
    max_speed_sq = std::max(max_speed_sq, is_mobile ? v2 : 0.0);
  }
  return DriftResult{lowest, max_speed_sq};
}

}  // namespace

void halfKicks(const VerletArrays& a, const VerletConstants& c, std::size_t begin, std::size_t end) {
  DEM_VERLET_UNALIAS(a);
  const double h = 0.5 * c.dt;
  const Vec3 hg = h * c.gravity;
#pragma omp simd
  for (std::size_t i = begin; i < end; ++i) DEM_VERLET_KICK(i);
}

DriftResult kickAndDrift(const VerletArrays& a, const VerletConstants& c, int kicks, std::size_t begin,
                         std::size_t end) {
  return kicks == 2 ? kickSpendDrift<2>(a, c, begin, end) : kickSpendDrift<1>(a, c, begin, end);
}

}  // namespace dem
