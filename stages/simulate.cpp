// simulate: one ensemble member, config + seed -> run.h5 + run.manifest.json (DESIGN Sec. 1).
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cg/run_sampler.hpp"
#include "dem/systems.hpp"
#include "io/atomic_file.hpp"
#include "io/cli.hpp"
#include "io/config_json.hpp"
#include "io/manifest.hpp"
#include "io/progress.hpp"
#include "io/run_file.hpp"

namespace {

const char* kUsage = R"(simulate: run one DEM ensemble member of the bin or inclined flow.

usage: simulate --config CONFIG.json --seed S --out RUN.h5 [options]

  --config FILE     the run config (data/<profile>/bin.json, incline.json); every key required
  --set KEY=VALUE   override one config value, e.g. --set bin.outlet_width=6 (repeatable)
  --seed S          the member's seed (>= 0): its own random fill and re-insertion stream
  --out RUN.h5      output; RUN.manifest.json and RUN.xdmf are written beside it
  --threads N       OpenMP threads (default 1; results do not depend on it)
  --steps N         override run.steps (for quick looks)
  --quiet           no progress line

Writes the per-run coarse-graining sums, the n(y) histogram, the time series (kinetic
energy, discharged mass, free surface, contacts), particle frames every
run.frame_interval_steps and the final state. Files appear only when complete.)";

}  // namespace

int main(int argc, char** argv) {
  io::CommandLine cli(argc, argv, kUsage, {"--config", "--set", "--seed", "--out", "--threads", "--steps"},
                      {"--quiet"});
  try {
    const std::string out = cli.get("--out");
    const long long seed = std::stoll(cli.get("--seed"));
    if (seed < 0) cli.fail("--seed = " + std::to_string(seed) + " must be >= 0");
    const int threads = std::stoi(cli.get("--threads", "1"));
    if (threads < 1 || threads > 256) cli.fail("--threads = " + std::to_string(threads) + " must be in [1, 256]");
    omp_set_num_threads(threads);

    nlohmann::json config_json = io::loadConfigJson(cli.get("--config"));
    for (const std::string& assignment : cli.getAll("--set")) io::applyOverride(config_json, assignment);
    if (cli.has("--steps")) config_json["run"]["steps"] = std::stol(cli.get("--steps"));
    const dem::SimulationConfig config = io::simulationConfigFromJson(config_json);
    const nlohmann::json resolved = io::toJson(config);

    const auto start = std::chrono::steady_clock::now();
    dem::BuiltSystem system = dem::buildSystem(config, static_cast<std::uint64_t>(seed));
    dem::Simulation sim(system.spec, std::move(system.particles));
    cg::RunSampler sampler(config, system.spec.domain);

    const std::string tmp = io::temporaryPath(out);
    io::H5Writer file(tmp);
    std::vector<std::string> frame_groups;
    std::vector<double> frame_times;
    const std::size_t mobile = sim.particles().countMobile();
    io::Progress progress(config.run.steps, mobile, !cli.has("--quiet"));
    sampler.observe(sim);
    for (long s = 0; s < config.run.steps; ++s) {
      sim.step();
      sampler.observe(sim);
      if (config.run.frame_interval_steps > 0 && sim.stepCount() % config.run.frame_interval_steps == 0) {
        frame_groups.push_back("frames/" + std::to_string(frame_groups.size()));
        frame_times.push_back(sim.time());
        io::writeFrame(file, frame_groups.back(), sim);
      }
      progress.update(sim.stepCount(), sim.time(), sim.dischargedMass());
    }
    progress.finish();
    io::writeFrame(file, "final", sim);
    io::writeRunSummary(file, resolved, system.base_height, sampler);
    file.close();
    io::commitFile(tmp, out);

    const std::filesystem::path out_path(out);
    const std::string stem = (out_path.parent_path() / out_path.stem()).string();
    std::vector<io::FileRecord> outputs{io::recordFile(out)};
    if (!frame_groups.empty()) {
      io::writeTextAtomically(stem + ".xdmf",
                              io::xdmfForFrames(out_path.filename().string(), frame_groups, frame_times,
                                                sim.particles().size()));
      outputs.push_back(io::recordFile(stem + ".xdmf"));
    }
    io::Manifest m;
    m.stage = "simulate";
    m.config = resolved;
    m.inputs = {io::recordFile(cli.get("--config"))};
    m.outputs = outputs;
    m.seed = seed;
    m.threads = threads;
    m.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const dem::PhaseTimers& t = sim.timers();
    m.extra = {{"timers_seconds",
                {{"neighbour", t.neighbour}, {"forces", t.forces}, {"integrate", t.integrate},
                 {"outlet", t.outlet}, {"coarse_graining", sampler.samplingSeconds()}}},
               {"particle_steps_per_second", mobile * static_cast<double>(config.run.steps) / m.wall_seconds},
               {"mass_rate", sampler.massRate()},
               {"window", {sampler.windowStart(), sampler.windowEnd()}},
               {"reinsertions", sim.reinsertionCount()},
               {"neighbour_rebuilds", sim.rebuildCount()},
               {"overrides", cli.getAll("--set")}};
    io::writeManifest(stem + ".manifest.json", m);
    std::cerr << "simulate: wrote " << out << " (mass rate " << sampler.massRate() << ", "
              << m.extra["particle_steps_per_second"].get<double>() << " particle-steps/s)\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
