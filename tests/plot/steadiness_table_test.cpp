// The steadiness table: the spin-up, the members' own windows and their drifts
// together, and the case's verdict, row by row.
#include <gtest/gtest.h>

#include <cmath>

#include "plot/steadiness_table.hpp"

namespace {

plot::CaseSteadiness branchedCase() {
  plot::CaseSteadiness c;
  c.name = "incline_A19.5";
  c.spin_ups = {{true, 240.0, 240.02}};
  c.members = c.admitted_members = 10;
  c.own_window_steady_members = 8;
  c.max_kinetic_energy_drift = 0.0123;
  c.max_mean_speed_drift = 0.0045;
  c.ensemble = {{"kinetic_energy", 3.7e-4, 0.84e-4, true}, {"mean_speed", 9.1e-4, 1.0e-4, false}};
  c.window_start = 250.0;
  c.window_end = 265.0;
  c.steady = true;
  return c;
}

}  // namespace

TEST(SteadinessTable, RowsSayWhenTheSpinUpBecameSteadyOrThatItNeverDid) {
  plot::CaseSteadiness steady = branchedCase(), never = branchedCase();
  never.name = "incline_A22.5";
  never.spin_ups = {{false, -1.0, 2000.0}};
  never.max_mean_speed_drift = std::nan("");
  never.steady = false;
  const std::string text = plot::steadinessText({steady, never});
  EXPECT_NE(text.find("incline_A19.5 | steady at t = 240 | 10/10 | 8/10 | 1.23 | 0.45 | "), std::string::npos)
      << text;
  EXPECT_NE(text.find("incline_A22.5 | not steady by t = 2000 | 10/10 | 8/10 | 1.23 | n/a"), std::string::npos) << text;
  EXPECT_NE(text.find("| NO"), std::string::npos);
  const std::string tex = plot::steadinessLatex({steady, never});
  EXPECT_NE(tex.find("incline\\_A22.5 & not steady by t = 2000"), std::string::npos) << tex;
  const std::string windows = plot::steadinessWindows({steady, never});
  EXPECT_NE(windows.find("0 incline_A19.5 1 240 240.02 250 265"), std::string::npos) << windows;
  EXPECT_NE(windows.find("1 incline_A22.5 0 -1 2000 250 265"), std::string::npos) << windows;
}

TEST(SteadinessTable, TheMembersMeanDriftsInPerCentPerHundredTimeUnitsFlaggedBeyondTheLimit) {
  plot::CaseSteadiness c = branchedCase();
  c.ensemble.push_back({"discharge_rate", 0.0, std::nan(""), false});
  const std::string text = plot::steadinessText({c});
  EXPECT_NE(text.find("| +3.70 +- 0.84 | +9.10 +- 1.00 ! | undetermined | 250.0-265.0 | yes"), std::string::npos)
      << text;
  c.ensemble.pop_back();  // an incline has no discharge series
  EXPECT_NE(plot::steadinessText({c}).find("! | - | 250.0"), std::string::npos) << plot::steadinessText({c});
  EXPECT_NE(plot::steadinessLatex({c}).find("+3.70 $\\pm$ 0.84 & +9.10 $\\pm$ 1.00 ! & - & yes"), std::string::npos)
      << plot::steadinessLatex({c});
}

TEST(SteadinessTable, AFillPerMemberGivesTheRangeOfItsSteadyTimesOrHowManyNeverBecameSteady) {
  plot::CaseSteadiness fills = branchedCase(), some_never = branchedCase(), from_rest = branchedCase();
  fills.name = "bin_D6";
  fills.spin_ups = {{true, 40.0, 40.01}, {true, 35.0, 35.02}, {true, 45.0, 45.0}};
  some_never.name = "bin_D7";
  some_never.spin_ups = {{true, 40.0, 40.01}, {false, -1.0, 200.0}, {false, -1.0, 199.5}};
  from_rest.name = "bin_D8";
  from_rest.spin_ups.clear();
  const std::string text = plot::steadinessText({fills, some_never, from_rest});
  EXPECT_NE(text.find("bin_D6 | 3 fills, steady at t = 35-45 |"), std::string::npos) << text;
  EXPECT_NE(text.find("bin_D7 | 3 fills, 2 not steady by t = 200 |"), std::string::npos) << text;
  EXPECT_NE(text.find("bin_D8 | none (from rest) |"), std::string::npos) << text;
  // the figure marks the first fill, whose series it shows
  const std::string windows = plot::steadinessWindows({fills, some_never, from_rest});
  EXPECT_NE(windows.find("0 bin_D6 1 40 40.01 250 265"), std::string::npos) << windows;
  EXPECT_NE(windows.find("2 bin_D8 1 -1 -1 250 265"), std::string::npos) << windows;
}
