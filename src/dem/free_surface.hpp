// Free-surface height from the particle heights (doc/DESIGN.md Sec. 4; the definition
// is given here, beside the code): the solid fraction is binned in horizontal slabs of thickness
// `slab` over the whole x-z area; scanning up from y_start, the free surface is the
// first height where the slab solid fraction falls below `threshold` (half a dense
// packing by default), linearly interpolated between slab centres. Freely falling
// re-inserted particles are too sparse to count as bed.
#pragma once
#include <vector>

#include "dem/domain.hpp"
#include "dem/particles.hpp"

namespace dem {

struct FreeSurfaceDefinition {
  double y_start = 3.0;    // scan from here (above the base's own structure)
  double slab = 1.0;       // slab thickness
  double threshold = 0.3;  // solid fraction that marks the surface
};

double freeSurfaceHeight(const Particles& p, const std::vector<std::uint8_t>& active, const Domain& domain,
                         const FreeSurfaceDefinition& def);

}  // namespace dem
