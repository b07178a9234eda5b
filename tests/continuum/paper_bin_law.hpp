// The paper's bin law (Sec. III.C power law, Table 1's two phi branches), the bin tests' law.
#pragma once
#include "continuum/power_law_fluid.hpp"

namespace continuum {

inline ContinuumLaw paperBinLaw() {
  ContinuumLaw law;
  law.viscosity = {2.024, 1.922};                 // paper Sec. III.C
  law.solid_fraction.low = {0.644, 0.256, 0.481};  // Table 1, bin I <= 0.03
  law.solid_fraction.high = {0.662, 0.112, 0.169}; // Table 1, bin I > 0.03
  law.solid_fraction.split = 0.03;
  return law;
}

}  // namespace continuum
