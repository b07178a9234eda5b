// simulate: one ensemble member, config + seed -> run.h5 + run.manifest.json (doc/DESIGN.md Sec. 1).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cg/run_sampler.hpp"
#include "cg/steadiness.hpp"
#include "dem/branching.hpp"
#include "dem/sanity_guard.hpp"
#include "dem/simd_path.hpp"
#include "dem/systems.hpp"
#include "io/atomic_file.hpp"
#include "io/branch_origin.hpp"
#include "io/checkpoint.hpp"
#include "io/cli.hpp"
#include "io/config_json.hpp"
#include "io/manifest.hpp"
#include "io/progress.hpp"
#include "io/run_file.hpp"
#include "io/steadiness_json.hpp"

namespace {

const char* kUsage = R"(simulate: run one DEM ensemble member of the bin or inclined flow.

usage: simulate --config CONFIG.json --seed S --out RUN.h5 [options]

  --config FILE     the run config (data/<profile>/bin.json, incline.json); every key required
  --set KEY=VALUE   override one config value, e.g. --set bin.outlet_width=6 (repeatable)
  --seed S          the member's seed (>= 0): its own random fill and re-insertion stream
  --out RUN.h5      output; RUN.manifest.json and RUN.xdmf are written beside it
  --threads N       OpenMP threads (default 1; results do not depend on it)
  --steps N         override run.steps (for quick looks)
  --until-steady    a spin-up: stop at the first neighbour rebuild after the time series (kinetic
                    energy, mean speed; for the bin the discharge rate) is steady over the trailing
                    steady.window (drift, and remaining approach where steady.max_remaining > 0),
                    judged every steady.check_interval, or after run.steps (the cap); with
                    steady.extrapolate_at, its flow is scaled once to where its mean speed is heading
                    (cg/steadiness.hpp). No coarse-graining; RUN.h5 gets the state (state/), the
                    manifest the verdict, the time it became steady and any extrapolation
  --from SPIN.manifest.json
                    a member branched from a spin-up's final state (its manifest is verified;
                    particles, contact and system must equal this config's): velocities perturbed
                    by run.branch_velocity_noise with this seed; run.steps and run.sample_start_time
                    count from the state's time. With --until-steady: a spin-up continued from
                    another's state, whose incline.angle_deg alone may differ
  --scale-flow F    with --until-steady --from: the state's velocities and spins times F first
  --checkpoint-interval N
                    write RUN.checkpoint.h5 at the first neighbour rebuild after every N
                    steps (default 100000; 0: never). Re-running the same command after a
                    kill resumes from it, and the result is identical to an uninterrupted run.
  --guard-interval N  check for blow-ups every N steps (default 500): non-finite values,
                    overlaps > 0.05 d, particles where none can be
  --quiet           no progress line

A member's manifest holds its own window's verdict (own_window_steady) and its spin-up's, which
admits it ("steady"; coarse-grain judges the members' drifts together), and the kernels'
instruction set. Writes the coarse-graining sums, the n(y) histogram, the time series, frames
every run.frame_interval_steps and the final state. Files appear only when complete.)";

}  // namespace

int run(int argc, char** argv) {
  io::CommandLine cli(argc, argv, kUsage, {"--config", "--set", "--seed", "--out", "--threads", "--steps",
                       "--checkpoint-interval", "--guard-interval", "--from", "--scale-flow"},
                      {"--quiet", "--until-steady"});
  const std::string out = cli.get("--out");
  const long long seed = cli.getInteger("--seed", 0, LLONG_MAX);
  const long long threads = cli.getInteger("--threads", 1, 1, 256);
  omp_set_num_threads(static_cast<int>(threads));
  const std::filesystem::path out_dir = std::filesystem::path(out).parent_path();
  if (!out_dir.empty() && !std::filesystem::is_directory(out_dir))
    cli.fail("--out " + out + ": the folder " + out_dir.string() + " does not exist");

  nlohmann::json config_json = io::loadConfigJson(cli.get("--config"));
  for (const std::string& assignment : cli.getAll("--set")) io::applyOverride(config_json, assignment);
  if (cli.has("--steps")) config_json["run"]["steps"] = cli.getInteger("--steps");
  const dem::SimulationConfig config = io::simulationConfigFromJson(config_json);
  const nlohmann::json resolved = io::toJson(config);

  const long checkpoint_interval = cli.getInteger("--checkpoint-interval", 100000, 0, LONG_MAX);
  const long guard_interval = cli.getInteger("--guard-interval", 500, 1, LONG_MAX);
  const bool until_steady = cli.has("--until-steady");
  std::optional<io::BranchOrigin> origin;
  if (cli.has("--from")) origin = io::readBranchOrigin(cli.get("--from"), resolved, until_steady);
  const double flow_scale = cli.has("--scale-flow") ? cli.getNumber("--scale-flow", 0.1, 10.0) : 1.0;
  if (cli.has("--scale-flow") && !(origin && until_steady)) cli.fail("--scale-flow needs --until-steady --from");
  const auto start = std::chrono::steady_clock::now();
  const std::string checkpoint_path = out + ".checkpoint.h5";
  std::optional<io::Checkpoint> checkpoint = io::readCheckpoint(checkpoint_path, resolved, seed);
  const dem::Particles* given = checkpoint ? &checkpoint->state.particles : origin ? &origin->state.particles : nullptr;
  dem::BuiltSystem system = dem::buildSystem(config, static_cast<std::uint64_t>(seed), given);
  const long origin_step = origin ? origin->state.steps : 0;
  const long end_step = origin_step + config.run.steps;
  const bool with_discharge = config.system == dem::SystemKind::Bin && config.bin.outlet_width > 0.0;
  cg::RunSampler sampler(config, system.spec.domain, origin_step, !until_steady);
  cg::SpinUpMonitor monitor(config.steady, with_discharge, origin ? origin->state.time : 0.0);
  std::vector<io::Frame> frames;
  std::optional<dem::Simulation> sim_holder;
  if (checkpoint) {
    std::cerr << "simulate: resuming from " << checkpoint_path << " at step " << checkpoint->state.steps << "\n";
    sampler.restore(checkpoint->progress, std::move(checkpoint->moment_sums), checkpoint->moment_samples,
                    std::move(checkpoint->profile_counts), checkpoint->profile_samples);
    frames = std::move(checkpoint->frames);
    sim_holder.emplace(system.spec, std::move(checkpoint->state));
    if (until_steady)  // the checks the run made before it stopped, again
      for (double t : sampler.series().time) {
        if (monitor.check(sampler.series(), t)) break;
        monitor.takeExtrapolation();  // made before the checkpoint: in its state already
      }
  } else if (origin) {
    dem::perturbVelocities(origin->state.particles, origin->state.active, static_cast<std::uint64_t>(seed),
                           config.run.branch_velocity_noise);
    dem::scaleVelocities(origin->state.particles, origin->state.active, flow_scale);
    sim_holder.emplace(system.spec, std::move(origin->state));
    sampler.observe(*sim_holder);
  } else {
    sim_holder.emplace(system.spec, std::move(system.particles));
    sampler.observe(*sim_holder);
  }
  dem::Simulation& sim = *sim_holder;
  const long last_checkpoint_at_resume = sim.stepCount();
  const double mean_diameter = 0.5 * (config.particles.diameter_min + config.particles.diameter_max);

  const std::size_t mobile = sim.particles().countMobile();
  io::Progress progress(config.run.steps, mobile, !cli.has("--quiet"));
  long last_checkpoint = sim.stepCount();
  // A spin-up ends right after a rebuild, where its state is exact.
  const long max_wait_steps = 1000000;
  auto finished = [&] {
    const long step = sim.stepCount();
    if (!until_steady) return step >= end_step;
    if (!(monitor.steady() || step >= end_step) || !sim.justRebuilt()) return false;
    return true;
  };
  // Steps with nothing to look at between them run as one advance().
  auto nextMultiple = [](long step, long every) { return (step / every + 1) * every; };
  long stop_step = -1;
  while (!finished()) {
    const long now = sim.stepCount();
    long target = std::min({end_step, sampler.nextObservation(now), nextMultiple(now, guard_interval)});
    if (until_steady && (monitor.steady() || now >= end_step)) {
      if (stop_step < 0) stop_step = now;
      if (now - stop_step > max_wait_steps)
        throw std::runtime_error("no neighbour rebuild within " + std::to_string(max_wait_steps) +
                                 " steps of the spin-up's end: its state cannot be saved exactly");
      target = now + 1;
    }
    if (config.run.frame_interval_steps > 0) target = std::min(target, nextMultiple(now, config.run.frame_interval_steps));
    if (checkpoint_interval > 0)  // once due, every step is looked at until one follows a rebuild
      target = std::min(target, std::max(now + 1, last_checkpoint + checkpoint_interval));
    sim.advance(target - now);
    sampler.observe(sim);
    const long step = sim.stepCount();
    if (until_steady && step % config.run.timeseries_interval_steps == 0 && !monitor.check(sampler.series(), sim.time()))
      if (const double f = monitor.takeExtrapolation(); f != 1.0) sim.scaleFlow(f);
    if (config.run.frame_interval_steps > 0 && step % config.run.frame_interval_steps == 0)
      frames.push_back(io::captureFrame(sim));
    if (step % guard_interval == 0) dem::checkSanity(sim, dem::GuardLimits{}, mean_diameter);
    if (checkpoint_interval > 0 && step - last_checkpoint >= checkpoint_interval && sim.justRebuilt() &&
        step < end_step && !(until_steady && monitor.steady())) {
      io::writeCheckpoint(checkpoint_path, resolved, seed, sim, sampler, frames);
      last_checkpoint = step;
    }
    progress.update(std::min(step, end_step) - origin_step, sim.time(), sim.dischargedMass());
  }
  progress.finish();

  const std::string tmp = io::temporaryPath(out);
  std::vector<std::string> frame_groups;
  std::vector<double> frame_times;
  {
    io::H5Writer file(tmp);
    for (const io::Frame& f : frames) {
      frame_groups.push_back("frames/" + std::to_string(frame_groups.size()));
      frame_times.push_back(f.time);
      io::writeFrame(file, frame_groups.back(), f);
    }
    io::writeFrame(file, "final", io::captureFrame(sim));
    io::writeRunSummary(file, resolved, system.base_height, sampler);
    if (until_steady) io::writeSimulationState(file, sim.state());
    file.close();
  }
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
  nlohmann::json steadiness;
  const cg::RunVerdict verdict =  // a spin-up's last judged window (it samples none), or its cap's
      until_steady && !monitor.steady() ? monitor.judge(sampler.series(), sim.time()) : monitor.lastVerdict();
  if (until_steady) {
    steadiness = io::spinUpJson(monitor, verdict, config.steady, config.run.steps * config.run.dt);
    if (origin) for (const io::FileRecord& f : origin->files) m.inputs.push_back(f);  // continued from it
  } else {
    steadiness = io::toJson(cg::assessSteadiness(sampler.series(), sampler.windowStart(), sampler.windowEnd(),
                                                 config.steady, with_discharge),
                            config.steady);
    steadiness["own_window_steady"] = steadiness["steady"];
    if (origin) {  // admitted by its spin-up; coarse-grain judges the members' drifts together
      steadiness["spin_up_steady"] = origin->steady;
      steadiness["steady"] = origin->steady;
      for (const io::FileRecord& f : origin->files) m.inputs.push_back(f);
    }
  }
  m.outputs = outputs;
  m.seed = seed;
  m.threads = threads;
  m.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const dem::PhaseTimers& t = sim.timers();
  m.extra = {{"timers_seconds",
              {{"neighbour", t.neighbour}, {"forces", t.forces}, {"integrate", t.integrate},
               {"outlet", t.outlet}, {"coarse_graining", sampler.samplingSeconds()}}},
             {"particle_steps_per_second",
              mobile * static_cast<double>(sim.stepCount() - std::max(origin_step, last_checkpoint_at_resume)) /
                  m.wall_seconds},
             {"mass_rate", sampler.massRate()},
             {"window", {sampler.windowStart(), sampler.windowEnd()}},
             {"reinsertions", sim.reinsertionCount()},
             {"resumed_from_step", checkpoint ? last_checkpoint_at_resume : -1},
             {"steadiness", steadiness},
             {"branched_from", origin ? nlohmann::json(origin->run_file) : nlohmann::json(nullptr)},
             {"origin_time", origin ? origin->time : 0.0}, {"flow_scale", flow_scale},
             {"neighbour_rebuilds", sim.rebuildCount()},
             {"overrides", cli.getAll("--set")}, {"simd_path", dem::simdPath()}};
  io::writeManifest(stem + ".manifest.json", m);
  std::filesystem::remove(checkpoint_path);  // the run is complete
  if (until_steady) std::cerr << "simulate: " << io::spinUpSummary(verdict, monitor.steadyTime(), sim.time()) << "\n";
  const std::string rate = until_steady ? "" : "mass rate " + std::to_string(sampler.massRate()) + ", ";
  std::cerr << "simulate: wrote " << out << " (" << rate << m.extra["particle_steps_per_second"].get<double>()
            << " particle-steps/s, kernels on " << dem::simdPath() << ")\n";
  return 0;
}

int main(int argc, char** argv) { return io::runReportingErrors(argc, argv, run); }
