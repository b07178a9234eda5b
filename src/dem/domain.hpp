// The simulation box: periodic in x and z (both of the paper's systems), open in y.
#pragma once
#include <cmath>

#include "dem/vec3.hpp"

namespace dem {

struct Domain {
  double x_lo = 0.0, x_length = 1.0;  // x in [x_lo, x_lo + x_length)
  double z_lo = 0.0, z_length = 1.0;  // z in [z_lo, z_lo + z_length)

  // Minimum-image separation along a periodic axis.
  static double minimumImage(double d, double length) { return d - length * std::nearbyint(d / length); }
  // The same for |d| < 3 length/2, as between list neighbours (positions are wrapped
  // at every rebuild and move less than skin/2 between): one compare-and-shift, no
  // division. Equal to minimumImage except exactly at |d| = length/2.
  static double nearImage(double d, double length) {
    const double half = 0.5 * length;
    // arithmetic, not branches: the hot pair loop stays branch-free
    return d - length * (static_cast<double>(d > half) - static_cast<double>(d < -half));
  }
  Vec3 separation(Vec3 from, Vec3 to) const {
    return {minimumImage(to.x - from.x, x_length), to.y - from.y, minimumImage(to.z - from.z, z_length)};
  }
  // Into [lo, lo + length). A coordinate inside already is kept as it is: no division
  // for most, and none pushed just below lo by the round-off of (x - lo) / length.
  double wrapX(double x) const { return wrap(x, x_lo, x_length); }
  double wrapZ(double z) const { return wrap(z, z_lo, z_length); }
  static double wrap(double u, double lo, double length) {
    if (u >= lo && u < lo + length) return u;
    return u - length * std::floor((u - lo) / length);
  }
};

}  // namespace dem
