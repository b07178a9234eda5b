// Measured restitution of a head-on binary collision (doc/DESIGN.md Sec. 2: at dt = 1e-4 it is
// not exactly the e_p = 0.9 the damping is set for; report it, never tune it).
// e = -(relative normal velocity after) / (before), in free space without gravity.
#pragma once
#include "dem/contact_law.hpp"

namespace bench {

// Two spheres of diameters d1, d2 (density 1) approaching at relative speed 1.
double measuredPairRestitution(const dem::ContactParameters& contact, double d1, double d2, double dt);
// A sphere of diameter d falling onto the flat base at speed 1.
double measuredWallRestitution(const dem::ContactParameters& contact, double d, double dt);

}  // namespace bench
