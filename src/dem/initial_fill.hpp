// A fresh random, non-overlapping loose fill for each seed (no stored initial
// state is shared between ensemble members): the sites of a simple cubic lattice of
// spacing a >= d_max above y_bottom, taken in a random order, each jittered by up to
// (a - d)/2 per axis so no two spheres touch, with diameters uniform in [d_min, d_max]
// and small random velocities. The dynamics then settles it.
#pragma once
#include <cstdint>

#include "dem/domain.hpp"
#include "dem/particles.hpp"
#include "dem/simulation_config.hpp"

namespace dem {

struct FillRegion {
  Domain domain;
  double y_bottom = 0.0;  // lowest sphere bottom
};

// Appends `count` spheres to p. Throws if the lattice cannot hold them below y = 500.
void addRandomFill(Particles& p, const FillRegion& region, const ParticleConfig& particles, double spacing,
                   std::uint64_t seed);

}  // namespace dem
