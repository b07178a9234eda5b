// The report's steadiness table (doc/DESIGN.md Sec. 9): per case, when its spin-up, or each member's
// own fill, became steady (or that it never did within its cap), how many members were admitted, how many
// own windows judged alone were steady (a diagnostic), their largest drifts, the
// members' mean drift rate of each series with its standard error, and coarse-grain's
// verdict on the case (cg/ensemble_steadiness.hpp).
#pragma once
#include <string>
#include <vector>

namespace plot {

struct SeriesDrift {
  std::string name;              // kinetic_energy, mean_speed, discharge_rate
  double mean_rate = 0.0;        // the members' mean drift, relative per unit time
  double standard_error = 0.0;   // of mean_rate (NaN: undetermined)
  bool steady = false;
};

struct SpinUpVerdict {
  bool steady = false;
  double steady_time = -1;  // when it became steady
  double end_time = -1;     // where its state was taken (the cap if never steady)
};

struct CaseSteadiness {
  std::string name;  // bin_D8, incline_A22.5
  // The spin-ups the members branched from, the first member's first (PROTOCOL=steady):
  // one per case, or one per member (a fill each); none when the members ran from rest.
  std::vector<SpinUpVerdict> spin_ups;
  std::size_t members = 0, admitted_members = 0, own_window_steady_members = 0;
  double max_kinetic_energy_drift = 0, max_mean_speed_drift = 0;  // |drift| over a member's window
  std::vector<SeriesDrift> ensemble;                              // the members' drifts together
  double window_start = 0, window_end = 0;                        // of the first member
  bool steady = false;                                            // coarse-grain's verdict
};

std::string steadinessText(const std::vector<CaseSteadiness>& cases);
std::string steadinessLatex(const std::vector<CaseSteadiness>& cases);
// One line per case for the figure of the approach to steady flow, with the first
// spin-up's times (-1 without one):
// index name steady spin_up_steady_time spin_up_end_time window_start window_end.
std::string steadinessWindows(const std::vector<CaseSteadiness>& cases);

}  // namespace plot
