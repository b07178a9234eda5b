// Blow-up guards: a run stops with the step, the particle and the
// value when a position or velocity is not finite, two spheres (or a sphere and the
// base) overlap by more than a fraction of the mean diameter, or a particle is where
// none can be (below the base by more than the outlet's exit depth, or far above the
// bed). Checked every few hundred steps: a blow-up grows within tens of steps.
#pragma once
#include <stdexcept>

#include "dem/simulation.hpp"

namespace dem {

struct GuardLimits {
  double max_overlap_fraction = 0.05;  // of the mean diameter; the steady bed sees ~1e-3
  double max_height = 1000.0;          // above the base
  double max_depth = 5.0;              // below the base (the outlet's exit depth is 2)
  double max_speed = 1000.0;
};

class BlowUpError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws BlowUpError naming the step, the particle id and the offending value.
void checkSanity(const Simulation& sim, const GuardLimits& limits, double mean_diameter);

}  // namespace dem
