// A spin-up samples no fields: its log line says what its last judged window measured.
#include <gtest/gtest.h>

#include "io/steadiness_json.hpp"

namespace {

cg::RunVerdict verdict() {
  cg::RunVerdict v;
  v.t_start = 20.0;
  v.t_end = 40.0;
  cg::SeriesVerdict speed{"mean_speed", {}, 0.0, true, "", {}, "", true};
  speed.drift.mean = 2.5;
  speed.drift.rate = -0.0003;  // -0.03 per unit time: -3 % per 100
  speed.approach.remaining = 0.004;
  speed.approach.remaining_se = 0.001;
  cg::SeriesVerdict discharge{"discharge_rate", {}, 0.0, true, "", {}, "", true};
  discharge.drift.mean = 80.61;
  discharge.drift.rate = 0.00004;  // +0.4 % per 100
  discharge.approach.remaining = 0.05;
  discharge.approach.remaining_se = 0.003;
  discharge.close_enough = false;
  cg::SeriesVerdict energy{"kinetic_energy", {}, 0.0, false, "window shorter than 3 batches", {}, "", true};
  v.series = {speed, discharge, energy};
  return v;
}

}  // namespace

TEST(SpinUpSummary, SaysWhenItBecameSteadyAndWhatItsWindowMeasured) {
  const std::string line = io::spinUpSummary(verdict(), 40.0, 40.5);
  EXPECT_NE(line.find("steady at t = 40;"), std::string::npos) << line;
  EXPECT_NE(line.find("over t = 20-40"), std::string::npos) << line;
  EXPECT_NE(line.find("mean_speed 2.5 (drift -3 %/100, 0.4 +- 0.1 % to go)"), std::string::npos) << line;
  EXPECT_NE(line.find("discharge_rate 80.61 (drift +0.4 %/100, 5 +- 0.3 % to go (too far))"),
            std::string::npos)
      << line;
  EXPECT_NE(line.find("kinetic_energy undetermined (window shorter than 3 batches)"), std::string::npos) << line;
}

TEST(SpinUpSummary, ASpinUpNotSteadyByItsCapSaysSo) {
  const std::string line = io::spinUpSummary(verdict(), -1.0, 100.0);
  EXPECT_NE(line.find("NOT steady by the cap, t = 100"), std::string::npos) << line;
  EXPECT_EQ(line.find("steady at"), std::string::npos) << line;
}
