// Set-up of the paper's two systems from a config and a seed (doc/DESIGN.md Sec. 2):
// the bin (flat base with a slot outlet, re-insertion above the free surface) and
// the inclined surface (tilted gravity over the fixed bumpy base).
#pragma once
#include <cstdint>

#include "dem/particles.hpp"
#include "dem/simulation.hpp"
#include "dem/simulation_config.hpp"

namespace dem {

struct BuiltSystem {
  SystemSpec spec;
  Particles particles;      // bumpy-base particles (fixed) first, then the flowing ones
  double base_height = 0;   // top of the base: y = 0 (bin) or the bumpy base's top
};

// With `state` (the particles of a branch origin or a checkpoint, bumpy base included), no
// particles are made: the base's top is read from the state's fixed particles instead of
// settling a new base (seconds of every inclined run), the same value.
BuiltSystem buildSystem(const SimulationConfig& config, std::uint64_t seed, const Particles* state = nullptr);

// gravity (g sin theta, -g cos theta, 0) for the incline; (0, -g, 0) for the bin.
Vec3 gravityVector(const SimulationConfig& config);

}  // namespace dem
