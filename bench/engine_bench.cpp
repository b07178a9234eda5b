// engine-bench: the DEM engine's speed on the paper's two systems at steady flow:
// particle-steps/s per core on 1 and 2 threads (and of two 1-thread runs
// side by side, what the two cores can do at once), time per phase, the
// coarse-graining cost per sample, contacts and neighbours per particle, rebuild
// interval, memory, and the measured restitution at the run's dt. Prints; asserts nothing.
#include <omp.h>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cg/run_sampler.hpp"
#include "dem/simd_path.hpp"
#include "io/cli.hpp"
#include "io/config_json.hpp"
#include "io/number_text.hpp"
#include "restitution_probe.hpp"
#include "core_latency.hpp"
#include "steady_state_cache.hpp"

namespace {

const char* kUsage = R"(engine-bench: DEM engine throughput at steady flow.

usage: engine-bench [options]

  --data DIR          config folder (default GR_SOURCE_DIR/data/default): bin.json, incline.json
  --cache DIR         where the steady states are kept (default build/bench)
  --system S          bin, incline or both (default both)
  --steps N           timed steps per measurement (default 3000)
  --settle-time T     time run to reach steady flow when no state is cached (default 20)
  --threads LIST      thread counts to time, comma separated (default 1,2)
  --skin S            override run.skin (the cached state does not depend on it)
  --near-skin G       the gap below which a listed pair is tested every step (default
                      SystemSpec's; a speed setting: no result depends on it)
  --closed-base       close the bin's outlet (the LAMMPS comparison's system)
  --simd LIST         the kernels' instruction-set paths to time, comma separated: best or
                      any of the paths this CPU runs (printed at the start); each is timed
                      in turn, the whole list --rounds times, so the paths share the minutes
  --rounds N          how often the --simd list is timed (default 1))";

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// "VmRSS" or "VmHWM" of this process, in MB.
double memoryMb(const std::string& key) {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind(key + ":", 0) == 0) return std::stod(line.substr(key.size() + 1)) / 1024.0;
  return 0.0;
}

double loadAverage() {
  std::ifstream f("/proc/loadavg");
  double load = 0.0;
  f >> load;
  return load;
}

// What the machine's cores do side by side: two 1-thread runs of the same state at
// once, one per core (the way an ensemble runs under make -j2), each timed over its
// engine steps alone. Their sum is the most that one run on two threads could reach
// on this host at this time; the cores of a shared machine need not be equally fast.
std::vector<double> sideBySideRates(const bench::SteadySystem& sys, long steps) {
  std::vector<double> rate(2, 0.0);
  const double mobile = static_cast<double>(sys.state.particles.countMobile());
#pragma omp parallel num_threads(2)
  {
    omp_set_num_threads(1);  // each run's own passes: one thread
    dem::Simulation sim(sys.built.spec, sys.state);
    sim.advance(200);
#pragma omp barrier
    const double t0 = omp_get_wtime();
    sim.advance(steps);
    rate[omp_get_thread_num()] = mobile * static_cast<double>(steps) / (omp_get_wtime() - t0);
  }
  return rate;
}

// Times the system on each thread count; returns the 1-thread rate per core-second
// (0 when 1 is not among the counts).
double timeSystem(const std::string& name, const bench::SteadySystem& sys, long steps, const std::vector<int>& threads) {
  const std::size_t mobile = sys.state.particles.countMobile();
  std::printf("\n== %s: %zu mobile particles, steady state at t = %.1f, dt = %g, skin = %g, near skin = %g,"
              " kernels on %s\n",
              name.c_str(), mobile, sys.state.time, sys.built.spec.dt, sys.built.spec.skin, sys.built.spec.near_skin,
              dem::simdPath().c_str());
  double one_thread_per_core = 0.0;
  double one_thread_rate = 0.0, two_thread_rate = 0.0;
  for (const int nt : threads) {
    omp_set_num_threads(nt);
    dem::Simulation sim(sys.built.spec, sys.state);
    dem::SimulationConfig sampled = sys.config;
    sampled.run.sample_start_time = sys.state.time;  // sample from the first timed step
    cg::RunSampler sampler(sampled, sys.built.spec.domain);
    sim.advance(200);  // warm the caches and the thread pool
    const dem::PhaseTimers before = sim.timers();
    const long rebuilds_before = sim.rebuildCount();
    const double near_before = sim.nearRefreshCount();
    const double load = loadAverage();
    const double line_ns = nt > 1 ? bench::coreToCoreNanoseconds() : 0.0;
    const double wall0 = omp_get_wtime(), cpu0 = cpuSeconds();
    const long start_step = sim.stepCount();
    double observe_seconds = 0.0;
    while (sim.stepCount() < start_step + steps) {  // as the simulate stage runs: advance() between looks
      sim.advance(std::min(sampler.nextObservation(sim.stepCount()), start_step + steps) - sim.stepCount());
      const double o0 = omp_get_wtime();
      sampler.observe(sim);
      observe_seconds += omp_get_wtime() - o0;
    }
    const double wall = omp_get_wtime() - wall0, cpu = cpuSeconds() - cpu0;
    const dem::PhaseTimers& t = sim.timers();
    const double engine = wall - observe_seconds;
    const double rate = mobile * static_cast<double>(steps) / engine;
    if (nt == 1) one_thread_rate = rate;
    if (nt == 2) two_thread_rate = rate;
    const long rebuilds = sim.rebuildCount() - rebuilds_before;
    const double near = sim.nearRefreshCount() - near_before;
    const double samples = static_cast<double>(sampler.moments().samples());
    // On a shared machine the CPU time is the fairer figure: per core = per CPU-second.
    const double per_cpu_second = mobile * static_cast<double>(steps) / cpu;
    if (nt == 1) one_thread_per_core = per_cpu_second;
    std::printf("threads %d (load before %.2f): %.3g particle-steps/s wall, %.3g per core-second of CPU time"
                " (cpu %.3g s for %.3g s wall)\n",
                nt, load, rate, per_cpu_second, cpu, wall);
    if (nt != 1 && one_thread_rate > 0.0) std::printf("  scaling vs 1 thread: %.2fx\n", rate / one_thread_rate);
    if (line_ns > 0.0)
      std::printf("  core to core: a cache line takes %.0f ns from one core to the other (measured just before)%s\n",
                  line_ns, line_ns > 5000.0 ? "; that long, the two threads share one core" : "");
    auto share = [&](double seconds) { return 100.0 * seconds / engine; };
    std::printf("  per step: neighbour %.1f us (%.1f%%), forces+kick %.1f us (%.1f%%), kick+drift %.1f us"
                " (%.1f%%), outlet %.1f us (%.1f%%)\n",
                1e6 * (t.neighbour - before.neighbour) / steps, share(t.neighbour - before.neighbour),
                1e6 * (t.forces - before.forces) / steps, share(t.forces - before.forces),
                1e6 * (t.integrate - before.integrate) / steps, share(t.integrate - before.integrate),
                1e6 * (t.outlet - before.outlet) / steps, share(t.outlet - before.outlet));
    std::printf("  coarse-graining: %.0f samples, %.2f ms per sample, %.2f%% of the step time at one sample per %d steps\n",
                samples, samples ? 1e3 * sampler.samplingSeconds() / samples : 0.0,
                100.0 * sampler.samplingSeconds() / engine, sys.config.run.sample_interval_steps);
    std::printf("  rebuild every %.1f steps, near pairs refreshed every %.1f; contacts/particle %.2f (each pair"
                " once); listed pairs/particle %.2f (half list), near %.2f\n",
                rebuilds ? static_cast<double>(steps) / rebuilds : 0.0, near > 0.0 ? static_cast<double>(steps) / near : 0.0,
                static_cast<double>(sim.contactCount()) / mobile,
                static_cast<double>(sim.neighbourList().pairCount()) / mobile,
                static_cast<double>(sim.nearPairCount()) / mobile);
    const dem::NeighbourList& list = sim.neighbourList();
    std::size_t largest = 0;
    for (std::size_t c = 0; c < list.chunkCount(); ++c)
      largest = std::max(largest, list.chunkBegin(c + 1) - list.chunkBegin(c));
    std::printf("  force chunks: %zu (mean %.0f particles, largest %zu): %zu tasks per parity to share among threads\n",
                list.chunkCount(), static_cast<double>(sim.particles().size()) / list.chunkCount(), largest,
                list.chunkCount() / 2);
    const dem::ChunkSchedule& schedule = sim.chunkSchedule();
    if (schedule.threads() > 1) {
      const double passes = std::max(1L, schedule.passes());
      std::printf("  per pass, summed over threads: %.1f us in the pass (waits included); %.2f chunks taken"
                  " from another thread's run; %.1f us a chunk waited for the chunks it needs or its step's"
                  " gate; %.1f us waiting at the end of a parallel region for the last thread; %.1f passes"
                  " per parallel region\n",
                  1e6 * schedule.busySeconds() / passes, schedule.steals() / passes,
                  1e6 * schedule.waitSeconds() / passes, 1e6 * schedule.idleSeconds() / passes,
                  passes / static_cast<double>(std::max(1L, schedule.regions())));
    }
  }
  std::printf("  memory: RSS %.1f MB, peak %.1f MB\n", memoryMb("VmRSS"), memoryMb("VmHWM"));
  if (two_thread_rate > 0.0) {  // after the memory line: it holds two more runs
    const std::vector<double> side = sideBySideRates(sys, steps);
    std::printf("two 1-thread runs side by side, one per core: %.3g + %.3g = %.3g particle-steps/s;"
                " 2 threads on one run reach %.0f%% of that\n",
                side[0], side[1], side[0] + side[1], 100.0 * two_thread_rate / (side[0] + side[1]));
  }
  return one_thread_per_core;
}


std::vector<int> parseThreads(const std::string& list) {
  std::vector<int> out;
  std::stringstream s(list);
  std::string item;
  while (std::getline(s, item, ',')) out.push_back(std::stoi(item));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  io::CommandLine cli(argc, argv, kUsage, {"--data", "--cache", "--system", "--steps", "--settle-time", "--threads", "--skin",
                                              "--near-skin", "--simd", "--rounds"},
                      {"--closed-base"});
  try {
    const std::string data = cli.get("--data", std::string(GR_SOURCE_DIR) + "/data/default");
    const std::string cache = cli.get("--cache", "build/bench");
    const std::string system = cli.get("--system", "both");
    if (system != "bin" && system != "incline" && system != "both")
      cli.fail("--system = " + system + " must be bin, incline or both");
    const long steps = std::stol(cli.get("--steps", "3000"));
    if (steps < 1) cli.fail("--steps = " + std::to_string(steps) + " must be >= 1");
    const double settle = std::stod(cli.get("--settle-time", "20"));
    const std::vector<int> threads = parseThreads(cli.get("--threads", "1,2"));
    const int settle_threads = omp_get_max_threads();
    const std::vector<std::string> paths = io::splitList(cli.get("--simd", "best"));
    if (paths.empty()) cli.fail("--simd names no path");
    const long long rounds = cli.getInteger("--rounds", 1);
    if (rounds < 1 || rounds > 100) cli.fail("--rounds = " + std::to_string(rounds) + " must be in [1, 100]");
    std::string runnable;
    for (const std::string& p : dem::availableSimdPaths()) runnable += (runnable.empty() ? "" : ", ") + p;
    std::printf("kernel paths this CPU runs, best first: %s\n", runnable.c_str());
    for (const std::string& p : paths) dem::useSimdPath(p);  // refuses a bad name before any timing
    std::vector<std::string> summary;

    for (const std::string name : {"bin", "incline"}) {
      if (system != "both" && system != name) continue;
      nlohmann::json j = io::loadConfigJson(data + "/" + name + ".json");
      if (name == std::string("bin")) j["bin"]["outlet_width"] = cli.has("--closed-base") ? 0.0 : 8.0;  // D_o = 8
      else j["incline"]["angle_deg"] = 22.5;
      const std::string label = std::string(name) + (cli.has("--closed-base") && name == std::string("bin") ? "_closed" : "");
      omp_set_num_threads(settle_threads);
      bench::SteadySystem sys = bench::steadySystem(j, settle, cache + "/steady_" + label + ".h5");
      if (cli.has("--skin")) sys.built.spec.skin = std::stod(cli.get("--skin"));
      if (cli.has("--near-skin")) sys.built.spec.near_skin = std::stod(cli.get("--near-skin"));
      for (long long r = 1; r <= rounds; ++r)
        for (const std::string& p : paths) {
          dem::useSimdPath(p);
          const double rate = timeSystem(label + (name == std::string("bin") ? " D_o = 8" : " theta = 22.5"), sys,
                                         steps, threads);
          char line[160];
          std::snprintf(line, sizeof line, "  %-12s %-8s round %lld: %.3g", label.c_str(), dem::simdPath().c_str(), r,
                        rate);
          summary.push_back(line);
        }
      dem::useSimdPath("best");
    }
    if (threads.front() == 1) {
      std::printf("\nparticle-steps per core-second on 1 thread, by path and round:\n");
      for (const std::string& line : summary) std::printf("%s\n", line.c_str());
    }

    dem::ContactParameters contact;  // the paper's: k_n = 1e6, e = 0.9, mu = 0.4, per-pair damping
    std::printf("\nmeasured restitution at dt = 1e-4 (e_p = 0.9; report, never tune):\n");
    for (const auto& [d1, d2] : {std::pair{0.9, 0.9}, {1.0, 1.0}, {1.1, 1.1}, {0.9, 1.1}})
      std::printf("  pair (%.1f, %.1f): %.4f\n", d1, d2, bench::measuredPairRestitution(contact, d1, d2, 1e-4));
    for (const double d : {0.9, 1.0, 1.1})
      std::printf("  wall, d = %.1f: %.4f\n", d, bench::measuredWallRestitution(contact, d, 1e-4));
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
