// The inclined flow's bumpy base (doc/DESIGN.md Sec. 2): a slice of thickness 1.2 d of a
// random close packing of d = 1 spheres, held fixed. The packing is made here, by
// settling frictionless, strongly damped spheres under gravity onto a floor in the
// periodic box; the slice is taken well above the floor (where the floor orders
// the packing) and shifted so the slice's centres lie in [0, thickness].
// Deterministic for a seed.
#pragma once
#include <cstdint>
#include <vector>

#include "dem/vec3.hpp"

namespace dem {

struct BumpyBaseParameters {
  double length = 15.0, width = 8.0;  // periodic x, z
  double thickness = 1.2;
  double diameter = 1.0;
  double pack_height = 7.0;   // height of the settled packing to slice from
  double slice_bottom = 2.5;  // centre height where the slice starts
  std::uint64_t seed = 1;
  int max_settle_time = 30;      // time units of settling at most
  double settled_energy = 1e-6;  // kinetic energy per sphere (m g d units) taken as at rest
};

// Centres of the base spheres (all of diameter `diameter`).
std::vector<Vec3> generateBumpyBase(const BumpyBaseParameters& params);

}  // namespace dem
