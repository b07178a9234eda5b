// A steady state of one benchmark system, saved once so a benchmark starts from steady
// flow in seconds: the system is built from its config (seed 1), run for settle_time,
// then to the next neighbour-list rebuild, and its dem::SimulationState is written to
// an HDF5 file; later calls read that file back when it matches the config.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "dem/simulation.hpp"
#include "dem/simulation_config.hpp"
#include "dem/systems.hpp"

namespace bench {

struct SteadySystem {
  dem::SimulationConfig config;
  dem::BuiltSystem built;     // spec and the initial particles
  dem::SimulationState state;  // taken right after a rebuild, at t >= settle_time
};

// Loads `cache_path` when it holds a state of this config and settle time; otherwise
// runs the system there (threads as set by OpenMP) and writes the file atomically.
SteadySystem steadySystem(const nlohmann::json& config_json, double settle_time, const std::string& cache_path);

}  // namespace bench
