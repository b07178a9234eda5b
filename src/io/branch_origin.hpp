// The steady state a member branches from (doc/DESIGN.md Sec. 9): a spin-up's final state, read
// through its verified manifest, with the spin-up's verdict.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dem/simulation.hpp"
#include "io/manifest.hpp"

namespace io {

struct BranchOrigin {
  dem::SimulationState state;
  bool steady = false;            // the spin-up's verdict
  double time = 0.0;              // the state's time
  std::string run_file;
  std::vector<FileRecord> files;  // the spin-up's manifest and run file, for the member's inputs
};

// Throws naming the manifest when it is not a spin-up (no state), or when its
// particles, contact or system block differ from `member_config`'s. A continuation (a
// spin-up started from another's steady state) may differ in incline.angle_deg alone.
BranchOrigin readBranchOrigin(const std::string& manifest_path, const nlohmann::json& member_config,
                              bool continuation = false);

}  // namespace io
