// Built once per instruction set and chosen at run time (dem/simd_path.hpp): Highway's
// foreach_target includes this file again for each path.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "dem/verlet.cpp"
#include <hwy/foreach_target.h>  // must come first

#include <hwy/highway.h>

#include <algorithm>
#include <cmath>

#include "dem/verlet.hpp"

HWY_BEFORE_NAMESPACE();
namespace dem {
namespace HWY_NAMESPACE {
namespace {

// One half kick of a sphere: (v, w) += (dt/2) (f/m + g, T/I). Gravity enters as an
// acceleration, so it is exact for any mass; the mask keeps it off the fixed and
// parked spheres (hg: (dt/2) g in lanes 0-2, zeros elsewhere).
inline void kick(Lanes8* __restrict motion, const Lanes8* __restrict load, const double* __restrict inv_mass,
                 const double* __restrict inv_inertia, const double* __restrict mobile, double h,
                 const Lanes8& hg, std::size_t i) {
  motion[i] =
      mulAdd(splat(h * inv_mass[i], h * inv_inertia[i]), load[i], mulAdd(hg, splat(mobile[i], 0.0), motion[i]));
}

Lanes8 halfGravity(const VerletConstants& c) {
  const Vec3 hg = (0.5 * c.dt) * c.gravity;
  Lanes8 r;
  r.setLinear(hg);
  return r;
}

template <int Kicks>
DriftResult kickSpendDrift(const VerletArrays& a, const VerletConstants& c, std::size_t begin, std::size_t end,
                           Vec3 frame) {
  // local pointers with no aliasing: no reload after each store
  Centre* __restrict centre = a.centre;
  Lanes8 *__restrict motion = a.motion, *__restrict load = a.load;
  const double *__restrict inv_mass = a.inv_mass, *__restrict inv_inertia = a.inv_inertia;
  const double* __restrict mobile = a.mobile;
  const double dt = c.dt, h = 0.5 * c.dt;
  const Lanes8 hg = halfGravity(c);
  double lowest = 1e300, max_speed_sq = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    // in registers from the load to the stores: a value read back from the line just
    // stored waits on the store
    const double m = mobile[i];
    const Lanes8 scale = splat(h * inv_mass[i], h * inv_inertia[i]), gravity = hg * splat(m, 0.0);
    Lanes8 line = motion[i];
    const Lanes8 f = load[i];
    for (int k = 0; k < Kicks; ++k) line = mulAdd(scale, f, gravity + line);
    motion[i] = line;
    load[i] = Lanes8{};
    const Vec3 v = line.linear();
    Centre& r = centre[i];
    const double xn = r.x + dt * v.x, yn = r.y + dt * v.y, zn = r.z + dt * v.z;
    r.x = xn;
    r.y = yn;
    r.z = zn;
    // the mask as arithmetic, not a branch: a masked sphere counts as far up and at rest
    lowest = std::min(lowest, (1.0 - m) * 1e300 + yn);
    const Vec3 u = v - frame;
    max_speed_sq = std::max(max_speed_sq, m * dot(u, u));
  }
  return DriftResult{lowest, max_speed_sq};
}

}  // namespace

void halfKicksPath(const VerletArrays& a, const VerletConstants& c, std::size_t begin, std::size_t end) {
  const Lanes8 hg = halfGravity(c);
  for (std::size_t i = begin; i < end; ++i)
    kick(a.motion, a.load, a.inv_mass, a.inv_inertia, a.mobile, 0.5 * c.dt, hg, i);
}

DriftResult kickAndDriftPath(const VerletArrays& a, const VerletConstants& c, int kicks, std::size_t begin,
                             std::size_t end, Vec3 frame) {
  return kicks == 2 ? kickSpendDrift<2>(a, c, begin, end, frame) : kickSpendDrift<1>(a, c, begin, end, frame);
}

}  // namespace HWY_NAMESPACE
}  // namespace dem
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace dem {

HWY_EXPORT(halfKicksPath);
HWY_EXPORT(kickAndDriftPath);

void halfKicks(const VerletArrays& a, const VerletConstants& c, std::size_t begin, std::size_t end) {
  HWY_DYNAMIC_DISPATCH(halfKicksPath)(a, c, begin, end);
}

DriftResult kickAndDrift(const VerletArrays& a, const VerletConstants& c, int kicks, std::size_t begin,
                         std::size_t end, Vec3 frame) {
  return HWY_DYNAMIC_DISPATCH(kickAndDriftPath)(a, c, kicks, begin, end, frame);
}

}  // namespace dem
#endif
