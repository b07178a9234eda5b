// The bin's flat frictional base, the plane y = y0, with a slot outlet |x - x_c| < D_o/2
// spanning z (doc/DESIGN.md Sec. 2). A particle touches the nearest point of the solid part:
// the plane itself above the solid, the slot's edge line above the slot, so the
// outlet edges act as edges. With no slot (D_o = 0) it is a plain floor.
#pragma once
#include <cmath>

#include "dem/vec3.hpp"

namespace dem {

struct FlatBase {
  double height = 0.0;         // y0
  double outlet_centre = 0.0;  // x_c
  double outlet_width = 0.0;   // D_o; 0 = closed

  // Nearest point of the solid part to r (x measured in the periodic frame of the box).
  Vec3 nearestSolidPoint(Vec3 r) const {
    const double half = 0.5 * outlet_width;
    const double dx = r.x - outlet_centre;
    if (std::fabs(dx) >= half) return {r.x, height, r.z};
    return {outlet_centre + (dx >= 0.0 ? half : -half), height, r.z};
  }
};

}  // namespace dem
