#include "cg/run_sampler.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cg {

BoxGrid gridForConfig(const dem::SimulationConfig& c, const dem::Domain& d) {
  const auto& g = c.coarse_grain;
  auto periodicAxis = [&](double lo, double length) {
    return GridAxis{lo, static_cast<std::size_t>(std::llround(length / g.spacing)), length /
                        std::llround(length / g.spacing), g.width, true};
  };
  const auto ny = static_cast<std::size_t>(std::llround(g.y_max / g.spacing));
  return BoxGrid(periodicAxis(d.x_lo, d.x_length), GridAxis{0.0, ny, g.spacing, g.width, false},
                 periodicAxis(d.z_lo, d.z_length));
}

RunSampler::RunSampler(const dem::SimulationConfig& config, const dem::Domain& domain, long origin_step,
                       bool sampling)
    : config_(config),
      moments_(gridForConfig(config, domain)),
      profile_(0.0, config.coarse_grain.y_max, config.coarse_grain.profile_bin),
      first_sample_step_(sampling ? origin_step + static_cast<long>(std::ceil(config.run.sample_start_time /
                                                                              config.run.dt - 1e-9))
                                  : std::numeric_limits<long>::max()) {}

void RunSampler::observe(const dem::Simulation& sim) {
  const long step = sim.stepCount();
  if (step % config_.run.timeseries_interval_steps == 0) record(sim);
  if (step >= first_sample_step_ && (step - first_sample_step_) % config_.run.sample_interval_steps == 0) {
    const double start = omp_get_wtime();
    sample(sim);
    sampling_seconds_ += omp_get_wtime() - start;
  }
}

long RunSampler::nextObservation(long step) const {
  const long series = config_.run.timeseries_interval_steps, every = config_.run.sample_interval_steps;
  const long next_series = (step / series + 1) * series;
  const long next_sample = step < first_sample_step_
                               ? first_sample_step_
                               : first_sample_step_ + ((step - first_sample_step_) / every + 1) * every;
  return std::min(next_series, next_sample);
}

void RunSampler::sample(const dem::Simulation& sim) {
  if (window_start_ < 0.0) {
    window_start_ = sim.time();
    mass_at_start_ = sim.dischargedMass();
  }
  window_end_ = sim.time();
  mass_at_end_ = sim.dischargedMass();
  addSample(sim, moments_, profile_, scratch_);
}

void addSample(const dem::Simulation& sim, MomentAccumulator& moments, HeightHistogram& profile,
               SampleScratch& scratch) {
  // the mobile particles, read where the engine keeps them
  const dem::Particles& p = sim.particles();
  std::vector<std::uint8_t>& mobile = scratch.mobile;
  mobile.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) mobile[i] = sim.active()[i] && !p.fixed[i];
  moments.addParticles(p.size(), p.x.data(), p.y.data(), p.z.data(), p.vx.data(), p.vy.data(), p.vz.data(),
                       p.radius.data(), p.mass.data(), mobile.data());
  // made over the engine's chunks, then binned by rows of boxes, each in parallel
  sim.contactsByChunk(scratch.chunk_contacts);
  moments.addContactLists(scratch.chunk_contacts);
  moments.endSample();
  profile.addHeights(p.size(), p.y.data(), mobile.data());
  profile.endSample();
}

void RunSampler::record(const dem::Simulation& sim) {
  const dem::Particles& p = sim.particles();
  double speed = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!sim.active()[i] || p.fixed[i]) continue;
    speed += std::sqrt(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
    ++n;
  }
  series_.time.push_back(sim.time());
  series_.discharged_mass.push_back(sim.dischargedMass());
  series_.kinetic_energy.push_back(sim.kineticEnergy());
  series_.free_surface.push_back(sim.freeSurface());
  series_.contacts.push_back(static_cast<double>(sim.contactCount()));
  series_.mean_speed.push_back(n ? speed / n : 0.0);
}

double RunSampler::massRate() const {
  return window_end_ > window_start_ ? (mass_at_end_ - mass_at_start_) / (window_end_ - window_start_) : 0.0;
}

void RunSampler::restore(const SamplerProgress& progress, std::vector<double> moment_sums,
                         std::size_t moment_samples, std::vector<double> profile_counts,
                         std::size_t profile_samples) {
  series_ = progress.series;
  window_start_ = progress.window_start;
  window_end_ = progress.window_end;
  mass_at_start_ = progress.mass_at_start;
  mass_at_end_ = progress.mass_at_end;
  moments_.restore(std::move(moment_sums), moment_samples);
  profile_.restore(std::move(profile_counts), profile_samples);
}

}  // namespace cg
