// The simulate stage advances from one step the sampler looks at to the next
// (RunSampler::nextObservation); that must record and sample exactly what looking at
// every step does. The samples are the same on any thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>

#include "cg/run_sampler.hpp"
#include "dem/initial_fill.hpp"
#include "dem/simulation.hpp"
#include "dem/systems.hpp"

namespace {

dem::SimulationConfig smallBin() {
  dem::SimulationConfig c;
  c.particles.count = 300;
  c.bin.width = 10.0;
  c.bin.thickness = 6.0;
  c.bin.outlet_width = 4.0;
  c.run.steps = 700;
  c.run.timeseries_interval_steps = 50;
  c.run.sample_interval_steps = 30;
  c.run.sample_start_time = 0.0133;  // step 133: not a multiple of either interval
  return c;
}

}  // namespace

TEST(RunSampler, AdvancingBetweenObservationsSeesWhatEveryStepSees) {
  const dem::SimulationConfig c = smallBin();
  const dem::BuiltSystem b = dem::buildSystem(c, 4);

  dem::Simulation every(b.spec, b.particles);
  cg::RunSampler each_step(c, b.spec.domain);
  while (every.stepCount() < c.run.steps) {
    every.step();
    each_step.observe(every);
  }

  dem::Simulation jumping(b.spec, b.particles);
  cg::RunSampler at_events(c, b.spec.domain);
  long looks = 0;
  while (jumping.stepCount() < c.run.steps) {
    const long next = std::min(c.run.steps, at_events.nextObservation(jumping.stepCount()));
    ASSERT_GT(next, jumping.stepCount());
    jumping.advance(next - jumping.stepCount());
    at_events.observe(jumping);
    ++looks;
  }

  EXPECT_LT(looks, 40);  // far fewer looks than steps
  EXPECT_GT(each_step.moments().samples(), 10u);
  EXPECT_EQ(at_events.moments().samples(), each_step.moments().samples());
  EXPECT_EQ(at_events.series().time, each_step.series().time);
  EXPECT_EQ(at_events.series().kinetic_energy, each_step.series().kinetic_energy);
  EXPECT_EQ(at_events.moments().sums(), each_step.moments().sums());
  EXPECT_EQ(at_events.windowStart(), each_step.windowStart());
}

// The contacts reach the moments one way, made per chunk of the engine and binned by
// rows of boxes, each in parallel: one sample of a dense, overlapping pack of 2000
// spheres (spacing below one diameter: contacts enough for the parallel binning) must
// give the same sums bit for bit on one, two and three threads.
TEST(RunSampler, ASampleIsTheSameOnOneTwoAndThreeThreads) {
  const dem::SimulationConfig c;  // its grid: boxes of h = w = 1, the tiled path
  dem::SystemSpec spec;
  spec.domain = dem::Domain{0.0, 12.0, 0.0, 12.0};
  spec.base = dem::FlatBase{0.0, 0.0, 0.0};
  dem::ParticleConfig pc;
  pc.count = 2000;
  dem::Particles p;
  dem::addRandomFill(p, dem::FillRegion{spec.domain, 0.0}, pc, 0.95, 3);
  auto sums = [&](int threads) {
    omp_set_num_threads(threads);
    const dem::Simulation sim(spec, p);
    cg::MomentAccumulator moments(cg::gridForConfig(c, spec.domain));
    cg::HeightHistogram profile(0.0, c.coarse_grain.y_max, c.coarse_grain.profile_bin);
    cg::SampleScratch scratch;
    cg::addSample(sim, moments, profile, scratch);
    return moments.sums();
  };
  const std::vector<double> one = sums(1), two = sums(2), three = sums(3);
  omp_set_num_threads(1);
  double contacts = 0.0;
  for (std::size_t k = cg::moment::kContacts; k < one.size(); k += cg::moment::kPerBox) contacts += one[k];
  EXPECT_GT(contacts, 2048.0);  // above the moments' threshold for the parallel binning
  for (const std::vector<double>* other : {&two, &three})
    for (std::size_t k = 0; k < one.size(); ++k)
      ASSERT_EQ((*other)[k], one[k]) << "slot " << k % cg::moment::kPerBox << " of box " << k / cg::moment::kPerBox;
}
