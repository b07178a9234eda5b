// Velocity Verlet's per-sphere updates (paper Sec. II) over a range of spheres,
//   half kick:  v += (dt/2) (f/m + g),  w += (dt/2) T/I
//   drift:      r += dt v
// as flat loops with no branch, each sphere's motion (v, w) and load (f, T) updated as
// one line of eight lanes (dem/lanes8.hpp). Each sphere carries a
// mask, mobile = 1 (active and free) or 0 (fixed, or parked after leaving): it masks
// gravity and the drift's summary. A masked sphere does not move anyway: a fixed one
// has 1/m = 1/I = 0, a parked one zero velocity and zero force.
//
// No product is fused with a sum (CMakeLists.txt), so that any split of the same
// updates into passes (the fused and the separate steps of Simulation), and every
// instruction set the kernels are built for (dem/simd_path.hpp), gives the same bits.
#pragma once
#include <cstddef>

#include "dem/centre.hpp"
#include "dem/lanes8.hpp"
#include "dem/vec3.hpp"

namespace dem {

struct VerletArrays {
  Centre* centre;  // position, with the radius, as one line (dem/centre.hpp)
  Lanes8* motion;     // (v, w): velocity and angular velocity
  Lanes8* load;       // (f, T): force and torque
  const double *inv_mass, *inv_inertia, *mobile;
};

struct VerletConstants {
  double dt;
  Vec3 gravity;
};

// What a drift learns on the way, over the mobile spheres: the lowest centre and the
// largest speed in a given frame.
struct DriftResult {
  double lowest_y = 1e300;
  double max_speed_sq = 0.0;  // the largest |v - frame|^2 of the drift
};

// The second half kick of spheres [begin, end).
void halfKicks(const VerletArrays& a, const VerletConstants& c, std::size_t begin, std::size_t end);

// `kicks` half kicks (1: a step's first; 2: a step's second and the next one's first),
// then the forces are zeroed (spent: the force pass adds each pair to both spheres)
// and the spheres drift; their speeds are measured relative to `frame`.
DriftResult kickAndDrift(const VerletArrays& a, const VerletConstants& c, int kicks, std::size_t begin,
                         std::size_t end, Vec3 frame);

}  // namespace dem
