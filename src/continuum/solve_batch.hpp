// Independent bin solves shared out over threads. Each solve is serial and deterministic
// and the outcomes come back in the order given, so they do not depend on the thread count.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "continuum/bin_flow.hpp"

namespace continuum {

struct BinSolveJob {
  const ContinuumLaw* law = nullptr;
  BinFlowSettings settings;
  std::string label;  // for the progress line ("bin D_o = 8, power law")
};

struct BinSolveOutcome {
  std::optional<BinFlowResult> result;
  std::string error;  // what the solver threw, when it threw (a law it cannot take is a result too)
  double seconds = 0.0;  // the solve's own wall time (for the progress line and the manifest only)
};

// Solves every job on up to `threads` threads, the finest grids first (they take longest).
// `on_done` hears of each outcome as it ends, one at a time (never concurrently).
std::vector<BinSolveOutcome> solveBinFlows(const std::vector<BinSolveJob>& jobs, int threads,
                                           const std::function<void(const BinSolveJob&, const BinSolveOutcome&)>& on_done = {});

}  // namespace continuum
