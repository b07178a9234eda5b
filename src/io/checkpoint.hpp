// Restart files of `simulate`: everything a run needs to go on
// bit for bit (the simulation state taken right after a neighbour-list rebuild, the
// coarse-graining sums, the n(y) histogram, the time series and the frames so far),
// written atomically to <run>.checkpoint.h5 and tagged with the resolved config and
// seed, so a checkpoint of another run is never resumed.
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cg/run_sampler.hpp"
#include "dem/simulation.hpp"
#include "io/h5_file.hpp"
#include "io/run_file.hpp"

namespace io {

struct Checkpoint {
  dem::SimulationState state;
  cg::SamplerProgress progress;
  std::vector<double> moment_sums;
  std::size_t moment_samples = 0;
  std::vector<double> profile_counts;
  std::size_t profile_samples = 0;
  std::vector<Frame> frames;
};

// The simulation state alone under "state/" (checkpoints, the benchmark's cached
// steady states).
void writeSimulationState(H5Writer& file, const dem::SimulationState& state);
dem::SimulationState readSimulationState(const H5Reader& file);

void writeCheckpoint(const std::string& path, const nlohmann::json& config, long long seed,
                     const dem::Simulation& sim, const cg::RunSampler& sampler, const std::vector<Frame>& frames);

// The checkpoint at `path` if it exists and belongs to this config and seed; none
// otherwise. A checkpoint that exists but is unreadable is an error naming it.
std::optional<Checkpoint> readCheckpoint(const std::string& path, const nlohmann::json& config, long long seed);

}  // namespace io
