#include "io/checkpoint.hpp"

#include <filesystem>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/h5_file.hpp"

namespace io {
namespace {

// The particle arrays of a state, by name, so writing and reading list them once.
template <typename P>
auto doubleArrays(P& p) {
  return std::vector<std::pair<const char*, decltype(&p.x)>>{
      {"x", &p.x}, {"y", &p.y}, {"z", &p.z}, {"vx", &p.vx}, {"vy", &p.vy}, {"vz", &p.vz},
      {"wx", &p.wx}, {"wy", &p.wy}, {"wz", &p.wz}, {"fx", &p.fx}, {"fy", &p.fy}, {"fz", &p.fz},
      {"tx", &p.tx}, {"ty", &p.ty}, {"tz", &p.tz}, {"radius", &p.radius}, {"mass", &p.mass},
      {"inv_mass", &p.inv_mass}, {"inv_inertia", &p.inv_inertia}};
}

std::vector<std::int64_t> widen(const std::vector<std::uint8_t>& v) { return {v.begin(), v.end()}; }
std::vector<std::uint8_t> narrow(const std::vector<std::int64_t>& v) {
  std::vector<std::uint8_t> out;
  for (auto x : v) out.push_back(static_cast<std::uint8_t>(x));
  return out;
}

void writeSeries(H5Writer& f, const cg::TimeSeries& t) {
  for (auto [name, v] : {std::pair{"time", &t.time}, {"discharged_mass", &t.discharged_mass},
                         {"kinetic_energy", &t.kinetic_energy}, {"free_surface", &t.free_surface},
                         {"contacts", &t.contacts}, {"mean_speed", &t.mean_speed}})
    f.writeDoubles(std::string("sampler/series/") + name, *v, {v->size()});
}

cg::TimeSeries readSeries(const H5Reader& f) {
  cg::TimeSeries t;
  for (auto [name, v] : {std::pair{"time", &t.time}, {"discharged_mass", &t.discharged_mass},
                         {"kinetic_energy", &t.kinetic_energy}, {"free_surface", &t.free_surface},
                         {"contacts", &t.contacts}, {"mean_speed", &t.mean_speed}})
    *v = f.readDoubles(std::string("sampler/series/") + name);
  return t;
}

}  // namespace

void writeSimulationState(H5Writer& f, const dem::SimulationState& s) {
  const std::size_t n = s.particles.size();
  for (auto [name, v] : doubleArrays(s.particles)) f.writeDoubles(std::string("state/") + name, *v, {n});
  f.writeInts("state/fixed", widen(s.particles.fixed), {n});
  f.writeInts("state/reinserted", widen(s.particles.reinserted), {n});
  f.writeInts("state/id", s.particles.id, {n});
  f.writeInts("state/active", widen(s.active), {n});
  f.writeInts("state/counters", {s.steps, s.reinsertions, s.reinsertion_attempts, s.rebuilds}, {4});
  f.writeScalar("state/time", s.time);
  f.writeScalar("state/discharged_mass", s.discharged_mass);
}

dem::SimulationState readSimulationState(const H5Reader& f) {
  dem::SimulationState s;
  dem::Particles& p = s.particles;
  for (auto [name, v] : doubleArrays(p)) *v = f.readDoubles(std::string("state/") + name);
  p.fixed = narrow(f.readInts("state/fixed"));
  p.reinserted = narrow(f.readInts("state/reinserted"));
  p.id = f.readInts("state/id");
  s.active = narrow(f.readInts("state/active"));
  const std::vector<std::int64_t> counters = f.readInts("state/counters");
  if (counters.size() != 4) throw std::runtime_error("state/counters is malformed (need 4 values)");
  s.steps = counters[0];
  s.reinsertions = counters[1];
  s.reinsertion_attempts = counters[2];
  s.rebuilds = counters[3];
  s.time = f.readScalar("state/time");
  s.discharged_mass = f.readScalar("state/discharged_mass");
  return s;
}

void writeCheckpoint(const std::string& path, const nlohmann::json& config, long long seed,
                     const dem::Simulation& sim, const cg::RunSampler& sampler, const std::vector<Frame>& frames) {
  const dem::SimulationState s = sim.state();
  const std::string tmp = temporaryPath(path);
  {
    H5Writer f(tmp);
    f.writeString("config", config.dump());
    f.writeString("seed", std::to_string(seed));
    writeSimulationState(f, s);
    const cg::SamplerProgress p = sampler.progress();
    writeSeries(f, p.series);
    f.writeDoubles("sampler/window", {p.window_start, p.window_end, p.mass_at_start, p.mass_at_end}, {4});
    f.writeDoubles("sampler/moments", sampler.moments().sums(), {sampler.moments().sums().size()});
    f.writeDoubles("sampler/profile", sampler.profile().counts(), {sampler.profile().counts().size()});
    f.writeInts("sampler/samples",
                {static_cast<std::int64_t>(sampler.moments().samples()),
                 static_cast<std::int64_t>(sampler.profile().samples()), static_cast<std::int64_t>(frames.size())},
                {3});
    for (std::size_t k = 0; k < frames.size(); ++k) writeFrame(f, "frames/" + std::to_string(k), frames[k]);
    f.close();
  }
  commitFile(tmp, path);
}

std::optional<Checkpoint> readCheckpoint(const std::string& path, const nlohmann::json& config, long long seed) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  H5Reader f(path);
  if (f.readString("config") != config.dump() || f.readString("seed") != std::to_string(seed))
    return std::nullopt;  // another run's checkpoint: start afresh (it is overwritten)
  Checkpoint c;
  c.state = readSimulationState(f);
  c.progress.series = readSeries(f);
  const std::vector<double> w = f.readDoubles("sampler/window");
  c.progress.window_start = w.at(0);
  c.progress.window_end = w.at(1);
  c.progress.mass_at_start = w.at(2);
  c.progress.mass_at_end = w.at(3);
  c.moment_sums = f.readDoubles("sampler/moments");
  c.profile_counts = f.readDoubles("sampler/profile");
  const std::vector<std::int64_t> samples = f.readInts("sampler/samples");
  c.moment_samples = static_cast<std::size_t>(samples.at(0));
  c.profile_samples = static_cast<std::size_t>(samples.at(1));
  for (std::int64_t k = 0; k < samples.at(2); ++k) c.frames.push_back(readFrame(f, "frames/" + std::to_string(k)));
  return c;
}

}  // namespace io
