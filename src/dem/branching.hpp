// Members branched from one steady state (doc/DESIGN.md Sec. 9): each adds its own small
// Gaussian noise to the velocities, keyed by (seed, particle id), so that the chaos
// of the collisions makes the members' microstates independent within a few
// collision times while their mean flow starts steady.
#pragma once
#include <cstdint>
#include <vector>

#include "dem/particles.hpp"

namespace dem {

// v += noise * N(0, 1) per component, for every active mobile particle.
void perturbVelocities(Particles& particles, const std::vector<std::uint8_t>& active, std::uint64_t seed,
                       double noise);

// v *= factor and w *= factor, for every active mobile particle: a continued spin-up
// started nearer a faster (or slower) steady flow of the same shape.
void scaleVelocities(Particles& particles, const std::vector<std::uint8_t>& active, double factor);

}  // namespace dem
