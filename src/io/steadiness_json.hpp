// The steadiness verdicts (cg/steadiness.hpp, cg/ensemble_steadiness.hpp) as they go
// into manifests, and back.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cg/ensemble_steadiness.hpp"
#include "cg/steadiness.hpp"
#include "io/manifest.hpp"

namespace io {

nlohmann::json toJson(const cg::RunVerdict& verdict, const dem::SteadyConfig& criterion);
nlohmann::json toJson(const cg::EnsembleVerdict& verdict, const dem::SteadyConfig& criterion);
// A spin-up's: its last judged window (or its cap's), whether and when it became steady,
// its cap and the extrapolation it made (null: none).
nlohmann::json spinUpJson(const cg::SpinUpMonitor& monitor, const cg::RunVerdict& verdict,
                          const dem::SteadyConfig& criterion, double cap_time);

// A spin-up's verdict in one line for its log: steady at steady_time (negative: not
// steady by the cap, at `now`) and, over its last judged window, each series' mean and
// drift ("discharge_rate 80.6 (drift +0.4 %/100)"). A spin-up samples no fields, so this
// is the discharge it measured.
std::string spinUpSummary(const cg::RunVerdict& verdict, double steady_time, double now);

// The member's manifest's extra.steadiness.steady; throws naming the manifest when it
// has no verdict (a run of an older program).
bool isSteadyRun(const Manifest& manifest, const std::string& manifest_path);

// What coarse-grain reads of one member's verdict.
struct MemberSteadiness {
  // A branched member is admitted by its spin-up's verdict, a member from rest by its
  // own window's (it is its own spin-up); the case is judged by the members' drifts
  // together (cg/ensemble_steadiness.hpp).
  bool admitted = false;
  bool own_window_steady = false;  // its own window judged alone (a diagnostic when branched)
  std::vector<cg::MemberSeriesDrift> drifts;
  double kinetic_energy_drift = 0.0, mean_speed_drift = 0.0;  // relative, across its window (NaN: none)
  dem::SteadyConfig criterion;                                // the rule it was judged by
};
MemberSteadiness readMemberSteadiness(const Manifest& manifest, const std::string& manifest_path);

}  // namespace io
