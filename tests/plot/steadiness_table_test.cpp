// The steadiness table: a case is steady only when its spin-up and every member are.
#include <gtest/gtest.h>

#include <cmath>

#include "plot/steadiness_table.hpp"

namespace {

plot::CaseSteadiness branchedCase() {
  plot::CaseSteadiness c;
  c.name = "incline_A19.5";
  c.branched = true;
  c.spin_up_steady = true;
  c.spin_up_steady_time = 240.0;
  c.spin_up_end_time = 240.02;
  c.members = c.steady_members = 10;
  c.max_kinetic_energy_drift = 0.0123;
  c.max_mean_speed_drift = 0.0045;
  c.window_start = 250.0;
  c.window_end = 265.0;
  return c;
}

}  // namespace

TEST(SteadinessTable, ACaseIsSteadyOnlyWhenItsSpinUpAndEveryMemberAre) {
  plot::CaseSteadiness c = branchedCase();
  EXPECT_TRUE(c.steady());
  c.steady_members = 9;
  EXPECT_FALSE(c.steady());
  c = branchedCase();
  c.spin_up_steady = false;
  EXPECT_FALSE(c.steady());
  c.branched = false;  // the literal protocol: members from rest, judged alone
  EXPECT_TRUE(c.steady());
  c.members = c.steady_members = 0;
  EXPECT_FALSE(c.steady());
}

TEST(SteadinessTable, RowsSayWhenTheSpinUpBecameSteadyOrThatItNeverDid) {
  plot::CaseSteadiness steady = branchedCase(), never = branchedCase();
  never.name = "incline_A22.5";
  never.spin_up_steady = false;
  never.spin_up_end_time = 2000.0;
  never.max_mean_speed_drift = std::nan("");
  const std::string text = plot::steadinessText({steady, never});
  EXPECT_NE(text.find("incline_A19.5 | steady at t = 240 | 10/10 | 1.23 | 0.45 | 250.0-265.0 | yes"), std::string::npos)
      << text;
  EXPECT_NE(text.find("incline_A22.5 | not steady by t = 2000 | 10/10 | 1.23 | n/a"), std::string::npos) << text;
  EXPECT_NE(text.find("| NO"), std::string::npos);
  const std::string tex = plot::steadinessLatex({steady, never});
  EXPECT_NE(tex.find("incline\\_A22.5 & not steady by t = 2000"), std::string::npos) << tex;
  const std::string windows = plot::steadinessWindows({steady, never});
  EXPECT_NE(windows.find("0 incline_A19.5 1 240 240.02 250 265"), std::string::npos) << windows;
  EXPECT_NE(windows.find("1 incline_A22.5 0 240 2000 250 265"), std::string::npos) << windows;
}
