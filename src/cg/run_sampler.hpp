// The run protocol of one ensemble member (doc/DESIGN.md Sec. 4 and 9): from sample_start_time on,
// every sample_interval_steps the particles and contacts of the simulation are added
// to the coarse-graining moments and the n(y) histogram; every
// timeseries_interval_steps the diagnostics (kinetic energy, discharged mass, free
// surface, contact count) are recorded. The steady mass flow rate is the mass that
// left through the outlet over the sampling window divided by its duration.
#pragma once
#include <vector>

#include "cg/height_histogram.hpp"
#include "cg/moments.hpp"
#include "dem/simulation.hpp"
#include "dem/simulation_config.hpp"

namespace cg {

struct TimeSeries {
  std::vector<double> time, discharged_mass, kinetic_energy, free_surface, contacts, mean_speed;
};

// The box grid a config asks for: x and z periodic over the box, y from 0 to y_max.
BoxGrid gridForConfig(const dem::SimulationConfig& config, const dem::Domain& domain);

// What one sample fills, kept from sample to sample: fresh contact lists (1.3 MB in
// the bin) would pay their first touch of new pages each time.
struct SampleScratch {
  std::vector<std::uint8_t> mobile;              // per particle: active and not fixed
  std::vector<dem::ContactList> chunk_contacts;  // per chunk of the engine
};

// One sample: the mobile particles and every contact of the current state into the
// moments and the n(y) histogram. The same call serves the run and the offline path
// (coarse-graining stored frames again, e.g. with another w).
void addSample(const dem::Simulation& sim, MomentAccumulator& moments, HeightHistogram& profile,
               SampleScratch& scratch);

// What a checkpoint keeps of a sampler beyond the moment sums and the histogram.
struct SamplerProgress {
  TimeSeries series;
  double window_start = -1.0, window_end = -1.0;
  double mass_at_start = 0.0, mass_at_end = 0.0;
};

class RunSampler {
 public:
  // origin_step: the step the run starts from (a member branched from a steady state
  // counts run.sample_start_time from there); sampling false records the time series only.
  RunSampler(const dem::SimulationConfig& config, const dem::Domain& domain, long origin_step = 0,
             bool sampling = true);

  // Call after every step, or at least at every step nextObservation() names; samples
  // when the step number says so.
  void observe(const dem::Simulation& sim);
  // The first step after `step` at which observe() records or samples: the steps
  // between may run as one Simulation::advance().
  long nextObservation(long step) const;

  const MomentAccumulator& moments() const { return moments_; }
  const HeightHistogram& profile() const { return profile_; }
  const TimeSeries& series() const { return series_; }
  double windowStart() const { return window_start_; }
  double windowEnd() const { return window_end_; }
  // Mass flow rate over the sampling window (0 before the window has begun).
  double massRate() const;
  double samplingSeconds() const { return sampling_seconds_; }

  SamplerProgress progress() const {
    return {series_, window_start_, window_end_, mass_at_start_, mass_at_end_};
  }
  // Continues from a checkpoint.
  void restore(const SamplerProgress& progress, std::vector<double> moment_sums, std::size_t moment_samples,
               std::vector<double> profile_counts, std::size_t profile_samples);

 private:
  void sample(const dem::Simulation& sim);
  void record(const dem::Simulation& sim);
  dem::SimulationConfig config_;
  MomentAccumulator moments_;
  HeightHistogram profile_;
  TimeSeries series_;
  long first_sample_step_;
  double window_start_ = -1.0, window_end_ = -1.0;
  double mass_at_start_ = 0.0, mass_at_end_ = 0.0;
  double sampling_seconds_ = 0.0;
  SampleScratch scratch_;
};

}  // namespace cg
