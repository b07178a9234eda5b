#include "steady_state_cache.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "io/atomic_file.hpp"
#include "io/config_json.hpp"
#include "io/h5_file.hpp"

namespace bench {
namespace {

using Array = std::vector<double> dem::Particles::*;
constexpr std::pair<const char*, Array> kArrays[] = {
    {"x", &dem::Particles::x},   {"y", &dem::Particles::y},   {"z", &dem::Particles::z},
    {"vx", &dem::Particles::vx}, {"vy", &dem::Particles::vy}, {"vz", &dem::Particles::vz},
    {"wx", &dem::Particles::wx}, {"wy", &dem::Particles::wy}, {"wz", &dem::Particles::wz},
    {"fx", &dem::Particles::fx}, {"fy", &dem::Particles::fy}, {"fz", &dem::Particles::fz},
    {"tx", &dem::Particles::tx}, {"ty", &dem::Particles::ty}, {"tz", &dem::Particles::tz},
    {"radius", &dem::Particles::radius}, {"mass", &dem::Particles::mass},
    {"inv_mass", &dem::Particles::inv_mass}, {"inv_inertia", &dem::Particles::inv_inertia}};

std::vector<std::int64_t> widen(const std::vector<std::uint8_t>& v) { return {v.begin(), v.end()}; }
std::vector<std::uint8_t> narrow(const std::vector<std::int64_t>& v) {
  std::vector<std::uint8_t> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = static_cast<std::uint8_t>(v[i]);
  return out;
}

void writeState(const std::string& path, const std::string& tag, const dem::SimulationState& s) {
  const std::string tmp = io::temporaryPath(path);
  {
    io::H5Writer f(tmp);
    const std::size_t n = s.particles.size();
    f.writeString("tag", tag);
    for (const auto& [name, member] : kArrays) f.writeDoubles(std::string("state/") + name, s.particles.*member, {n});
    f.writeInts("state/fixed", widen(s.particles.fixed), {n});
    f.writeInts("state/reinserted", widen(s.particles.reinserted), {n});
    f.writeInts("state/id", s.particles.id, {n});
    f.writeInts("state/active", widen(s.active), {n});
    f.writeInts("state/counters", {s.steps, s.reinsertions, s.reinsertion_attempts, s.rebuilds}, {4});
    f.writeScalar("state/time", s.time);
    f.writeScalar("state/discharged_mass", s.discharged_mass);
  }
  io::commitFile(tmp, path);
}

dem::SimulationState readState(const io::H5Reader& f) {
  dem::SimulationState s;
  for (const auto& [name, member] : kArrays) s.particles.*member = f.readDoubles(std::string("state/") + name);
  s.particles.fixed = narrow(f.readInts("state/fixed"));
  s.particles.reinserted = narrow(f.readInts("state/reinserted"));
  s.particles.id = f.readInts("state/id");
  s.active = narrow(f.readInts("state/active"));
  const std::vector<std::int64_t> c = f.readInts("state/counters");
  s.steps = c.at(0);
  s.reinsertions = c.at(1);
  s.reinsertion_attempts = c.at(2);
  s.rebuilds = c.at(3);
  s.time = f.readScalar("state/time");
  s.discharged_mass = f.readScalar("state/discharged_mass");
  return s;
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
      out.state = readState(f);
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
