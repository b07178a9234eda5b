// A case's steadiness from its members together (doc/DESIGN.md Sec. 9): is the members' mean
// drift over their sampling windows distinguishable from a drift below the limit?
//
// A member's own window (15 time units on the incline) is shorter than a few of the
// correlation times its spin-up's 100-unit window shows (2-6 units), so batch means
// within it understate the error of its own drift; and ten members judged one by one
// at k standard errors flag a steady case by chance alone. The members, though, are
// independent samples of the drift: their mean rate, with the standard error of their
// scatter (M - 1 degrees of freedom), is judged once per series by the spin-up's rule
// |rate| <= max_rate + k se (cg/steadiness.hpp).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "dem/simulation_config.hpp"

namespace cg {

struct MemberSeriesDrift {
  std::string name;   // kinetic_energy, mean_speed, discharge_rate
  double rate = 0.0;  // relative drift per unit time over the member's window (NaN: not measured)
};

struct EnsembleSeriesVerdict {
  std::string name;
  double mean_rate = 0.0;       // over the members
  double standard_error = 0.0;  // of mean_rate, from the members' scatter
  std::size_t members = 0;      // members with a measured rate
  bool steady = false;
  std::string undetermined;  // why no verdict (then not steady)
};

struct EnsembleVerdict {
  std::vector<EnsembleSeriesVerdict> series;  // in order of first appearance
  bool steady = false;                        // every series steady, and at least one judged
};

// `members[m]` lists member m's drifts. A series is judged over the members that
// measured it; fewer than 2 of them, or a member without it, leaves it undetermined.
EnsembleVerdict assessEnsembleSteadiness(const std::vector<std::vector<MemberSeriesDrift>>& members,
                                         const dem::SteadyConfig& criterion);

}  // namespace cg
