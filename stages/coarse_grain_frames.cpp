// coarse-grain-frames: coarse-grain the particle frames stored in a run file again
// (another box width or grid, without re-simulating). Writes a run file of the same
// format, which `coarse-grain` merges like any other.
#include <chrono>
#include <filesystem>
#include <iostream>

#include "cg/run_sampler.hpp"
#include "dem/systems.hpp"
#include "io/atomic_file.hpp"
#include "io/cli.hpp"
#include "io/config_json.hpp"
#include "io/manifest.hpp"
#include "io/run_file.hpp"

namespace {

const char* kUsage = R"(coarse-grain-frames: coarse-grain a run's stored particle frames again.

usage: coarse-grain-frames RUN.manifest.json --out NEW_RUN.h5 [--width W] [--spacing H] [--y-max Y]

  RUN.manifest.json  the manifest of a simulate run with frames (run.frame_interval_steps > 0);
                     its hashes are verified
  --out FILE         the new run file (same format as simulate's); FILE's manifest beside it
  --width W          Heaviside box width w (default: the run's coarse_grain.width)
  --spacing H        grid spacing of the box centres (default: the run's; must be <= W)
  --y-max Y          top of the grid (default: the run's)

Every frame is one sample: its particles and contacts (recomputed from the stored state
with the run's contact law) go into the moments. The time series and the mass flow rate
are copied from the run. With the run's own width and frames at its sampling steps, the
result equals the run's in-simulation sums to round-off.)";

}  // namespace

int run(int argc, char** argv) {
  io::CommandLine cli(argc, argv, kUsage, {"--out", "--width", "--spacing", "--y-max"});
  if (cli.positional().size() != 1) cli.fail("give exactly one run manifest");
  const auto start = std::chrono::steady_clock::now();
  const std::string manifest_path = cli.positional()[0];
  const io::Manifest run = io::readVerifiedManifest(manifest_path);
  std::string run_h5;
  for (const auto& f : run.outputs)
    if (f.path.size() > 3 && f.path.substr(f.path.size() - 3) == ".h5") run_h5 = f.path;
  if (run_h5.empty()) throw std::runtime_error("manifest " + manifest_path + " lists no .h5 output");

  nlohmann::json config = run.config;
  if (cli.has("--width")) config["coarse_grain"]["width"] = std::stod(cli.get("--width"));
  if (cli.has("--spacing")) config["coarse_grain"]["spacing"] = std::stod(cli.get("--spacing"));
  if (cli.has("--y-max")) config["coarse_grain"]["y_max"] = std::stod(cli.get("--y-max"));
  const dem::SimulationConfig c = io::simulationConfigFromJson(config);
  const dem::BuiltSystem system = dem::buildSystem(c, static_cast<std::uint64_t>(run.seed));

  io::H5Reader in(run_h5);
  cg::MomentAccumulator moments(cg::gridForConfig(c, system.spec.domain));
  cg::HeightHistogram profile(0.0, c.coarse_grain.y_max, c.coarse_grain.profile_bin);
  cg::SampleScratch scratch;
  std::size_t frames = 0;
  for (; in.has("frames/" + std::to_string(frames) + "/time"); ++frames) {
    const io::Frame f = io::readFrame(in, "frames/" + std::to_string(frames));
    const dem::Simulation sim(system.spec, io::particlesFromFrame(f, c.particles.density));
    cg::addSample(sim, moments, profile, scratch);
  }
  if (frames == 0) throw std::runtime_error(run_h5 + " holds no frames (run.frame_interval_steps was 0)");

  const std::string out = cli.get("--out");
  const std::string tmp = io::temporaryPath(out);
  {
    io::H5Writer file(tmp);
    const cg::TimeSeries series = io::readTimeSeries(in);
    io::writeRunSummary(file, io::toJson(c), in.readScalar("base_height"),
                        io::RunSummary{moments, profile, series, in.readScalar("flow/mass_rate"),
                                       in.readScalar("flow/window_start"), in.readScalar("flow/window_end")});
    io::writeFrame(file, "final", io::readFrame(in, "final"));
    file.close();
  }
  io::commitFile(tmp, out);
  const std::filesystem::path p(out);
  io::Manifest m;
  m.stage = "coarse-grain-frames";
  m.config = io::toJson(c);
  m.inputs = {io::recordFile(manifest_path), io::recordFile(run_h5)};
  m.outputs = {io::recordFile(out)};
  m.seed = run.seed;
  m.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m.extra = {{"frames", frames}};
  io::writeManifest((p.parent_path() / p.stem()).string() + ".manifest.json", m);
  std::cerr << "coarse-grain-frames: " << frames << " frames of " << run_h5 << " -> " << out << "\n";
  return 0;
}

int main(int argc, char** argv) { return io::runReportingErrors(argc, argv, run); }
