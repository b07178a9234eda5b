// The simulate stage advances from one step the sampler looks at to the next
// (RunSampler::nextObservation); that must record and sample exactly what looking at
// every step does.
#include <gtest/gtest.h>

#include <algorithm>

#include "cg/run_sampler.hpp"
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
