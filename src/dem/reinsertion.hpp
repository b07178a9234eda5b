// Outlet and re-insertion of the bin flow (paper Sec. II): a particle whose centre has
// fallen `exit_depth` below the base has left through the outlet; its mass is counted
// as discharged and it is put back at rest at a random (x, z) and a height uniform in
// [h + min_height, h + max_height] above the current free surface h, at a place where
// it overlaps no one (the draw is repeated until it does not). While the band is
// full (early in a run, when the loose initial fill is still falling through it) the
// particle waits and the next neighbour-list rebuild tries again.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "dem/domain.hpp"
#include "dem/particles.hpp"
#include "dem/random.hpp"

namespace dem {

struct ReinsertionParameters {
  double exit_depth = 2.0;  // centre below base - exit_depth: the particle has left
  double min_height = 1.0;  // above the free surface
  double max_height = 6.0;
  int max_attempts = 2000;      // draws per try
  double max_wait_time = 20.0;  // a particle waiting longer means the band never clears
};

// Draws a site for a sphere of radius R that overlaps none of the active particles;
// none when max_attempts draws all overlap.
std::optional<Vec3> findReinsertionSite(const Particles& p, const std::vector<std::uint8_t>& active, const Domain& domain,
                         double radius, double free_surface, const ReinsertionParameters& params,
                         CounterRng& rng);

}  // namespace dem
