#include "steady_state_cache.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/config_json.hpp"
#include "io/h5_file.hpp"

namespace bench {
namespace {

void writeState(const std::string& path, const std::string& tag, const dem::SimulationState& s) {
  const std::string tmp = io::temporaryPath(path);
  {
    io::H5Writer f(tmp);
    f.writeString("tag", tag);
    io::writeSimulationState(f, s);
  }
  io::commitFile(tmp, path);
}

}  // namespace

SteadySystem steadySystem(const nlohmann::json& config_json, double settle_time, const std::string& cache_path) {
  SteadySystem out;
  out.config = io::simulationConfigFromJson(config_json);
  out.built = dem::buildSystem(out.config, 1);
  const std::string tag = config_json.dump() + " settle_time=" + std::to_string(settle_time);
  if (std::filesystem::exists(cache_path)) {
    io::H5Reader f(cache_path);
    if (f.hasString("tag") && f.readString("tag") == tag) {
      out.state = io::readSimulationState(f);
      return out;
    }
  }
  std::cerr << "engine-bench: no steady state in " << cache_path << "; running to t = " << settle_time << "\n";
  dem::Simulation sim(out.built.spec, out.built.particles);
  sim.advance(static_cast<long>(settle_time / out.config.run.dt));
  while (!sim.justRebuilt()) sim.step();
  out.state = sim.state();
  std::filesystem::create_directories(std::filesystem::path(cache_path).parent_path());
  writeState(cache_path, tag, out.state);
  return out;
}

}  // namespace bench
