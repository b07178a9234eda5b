// The report's model macros: numbers in LaTeX, one value where the cases agree, the list
// of distinct values where they differ, nothing for a quantity the family lacks.
#include "plot/model_parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace {

std::map<std::string, std::string> byName(const std::vector<plot::Macro>& macros) {
  std::map<std::string, std::string> m;
  for (const plot::Macro& x : macros) {
    EXPECT_TRUE(m.emplace(x.name, x.value).second) << "macro " << x.name << " emitted twice";
  }
  return m;
}

plot::CaseParameters binCase(double outlet) {
  plot::CaseParameters c;
  c.particle_count = 2500;
  c.diameter_min = 0.9;
  c.diameter_max = 1.1;
  c.density = 1.0;
  c.stiffness = 1e6;
  c.restitution = 0.9;
  c.friction = 0.4;
  c.damping_model = "per_pair";
  c.dt = 1e-4;
  c.steps = 150000;
  c.sample_start_time = 7.0;
  c.sample_interval_steps = 100;
  c.coarse_grain_width = 1.0;
  c.steady_window = 20.0;
  c.max_drift_rate = 2e-4;
  c.steady_significance = 3.0;
  c.max_remaining = 0.01;
  c.remaining_significance = 1.0;
  c.extrapolate_at = 6.0;
  c.bin_width = 20.0;
  c.bin_thickness = 5.0;
  c.outlet_width = outlet;
  c.reinsert_min_height = 1.0;
  c.reinsert_max_height = 6.0;
  return c;
}

TEST(ModelParameters, NumbersAreWrittenForMathMode) {
  EXPECT_EQ(plot::latexNumber(0.9), "0.9");
  EXPECT_EQ(plot::latexNumber(20.0), "20");
  EXPECT_EQ(plot::latexNumber(19.5), "19.5");
  EXPECT_EQ(plot::latexNumber(1e6), "10^{6}");
  EXPECT_EQ(plot::latexNumber(1e-4), "10^{-4}");
  EXPECT_EQ(plot::latexNumber(2.5e-4), "2.5\\times10^{-4}");
  EXPECT_EQ(plot::latexNumber(-3e7), "-3\\times10^{7}");
  EXPECT_EQ(plot::latexNumber(0.0), "0");
  EXPECT_EQ(plot::latexNumber(std::nan("")), "n/a");
  EXPECT_EQ(plot::latexCount(2500), "2500");
  EXPECT_EQ(plot::latexCount(150000), "150\\,000");
  EXPECT_EQ(plot::latexCount(1000000), "1\\,000\\,000");
}

TEST(ModelParameters, DistinctValuesKeepCaseOrderAndSkipNaN) {
  const std::vector<double> v = plot::distinctValues({8, 6, std::nan(""), 8, 7, 6});
  EXPECT_EQ(v, (std::vector<double>{8, 6, 7}));
}

TEST(ModelParameters, BinFamilyGivesOneValuePerSharedQuantityAndTheOutletList) {
  const std::vector<plot::CaseParameters> cases = {binCase(6), binCase(7), binCase(8)};
  const auto m = byName(plot::familyMacros("bin", cases, 2));
  EXPECT_EQ(m.at("binParticleCount"), "2500");
  EXPECT_EQ(m.at("binDiameterMin"), "0.9");
  EXPECT_EQ(m.at("binDiameterMax"), "1.1");
  EXPECT_EQ(m.at("binStiffness"), "10^{6}");
  EXPECT_EQ(m.at("binRestitution"), "0.9");
  EXPECT_EQ(m.at("binFriction"), "0.4");
  EXPECT_EQ(m.at("binDampingModel"), "per\\_pair");
  EXPECT_EQ(m.at("binTimeStep"), "10^{-4}");
  EXPECT_EQ(m.at("binSteps"), "150\\,000");
  EXPECT_EQ(m.at("binTotalTime"), "15");           // steps dt = 150000 * 1e-4
  EXPECT_EQ(m.at("binSampleStartTime"), "7");
  EXPECT_EQ(m.at("binSampleIntervalSteps"), "100");
  EXPECT_EQ(m.at("binSampleInterval"), "0.01");    // n_s dt = 100 * 1e-4
  EXPECT_EQ(m.at("binSampleWindow"), "8");         // steps dt - sample start = 15 - 7
  EXPECT_EQ(m.at("binSteadyWindow"), "20");
  EXPECT_EQ(m.at("binMaxDriftRate"), "2\\times10^{-4}");
  EXPECT_EQ(m.at("binSteadySignificance"), "3");
  EXPECT_EQ(m.at("binSteadyMaxRemaining"), "0.01");
  EXPECT_EQ(m.at("binSteadyRemainingSignificance"), "1");
  EXPECT_EQ(m.at("binSteadyExtrapolateAt"), "6");
  EXPECT_EQ(m.at("binCgWidth"), "1");
  EXPECT_EQ(m.at("binWidth"), "20");
  EXPECT_EQ(m.at("binThickness"), "5");
  EXPECT_EQ(m.at("binOutletWidths"), "6, 7, 8");
  EXPECT_EQ(m.at("binReinsertMinHeight"), "1");
  EXPECT_EQ(m.at("binReinsertMaxHeight"), "6");
  EXPECT_EQ(m.at("binRunsPerCase"), "2");
  EXPECT_EQ(m.at("binNumCases"), "3");
  // The bin has no angle, length or bumpy base: those macros are not written.
  EXPECT_EQ(m.count("binAngles"), 0u);
  EXPECT_EQ(m.count("binBaseThickness"), 0u);
  EXPECT_EQ(m.count("binLength"), 0u);
}

TEST(ModelParameters, InclineFamilyAndQuantitiesThatDifferBetweenCases) {
  std::vector<plot::CaseParameters> cases;
  for (double angle : {19.5, 22.5}) {
    plot::CaseParameters c = binCase(0);
    c.outlet_width = c.bin_width = c.bin_thickness = c.reinsert_min_height = c.reinsert_max_height =
        plot::CaseParameters::kNone;
    c.incline_length = 15;
    c.incline_width = 5;
    c.angle_deg = angle;
    c.base_thickness = 1.2;
    c.particle_count = angle < 20 ? 1200 : 1300;  // a quantity that differs: both values, in case order
    cases.push_back(c);
  }
  const auto m = byName(plot::familyMacros("incline", cases, 4));
  EXPECT_EQ(m.at("inclineAngles"), "19.5, 22.5");
  EXPECT_EQ(m.at("inclineLength"), "15");
  EXPECT_EQ(m.at("inclineWidth"), "5");
  EXPECT_EQ(m.at("inclineBaseThickness"), "1.2");
  EXPECT_EQ(m.at("inclineParticleCount"), "1200, 1300");
  EXPECT_EQ(m.at("inclineRunsPerCase"), "4");
  EXPECT_EQ(m.count("inclineOutletWidths"), 0u);
  EXPECT_EQ(m.count("inclineThickness"), 0u);
}

TEST(ModelParameters, MaterialMacrosCoverOnlyTheSharedModel) {
  const auto m = byName(plot::materialMacros("model", {binCase(6)}));
  EXPECT_EQ(m.at("modelStiffness"), "10^{6}");
  EXPECT_EQ(m.count("modelWidth"), 0u);
  EXPECT_EQ(m.count("modelSteps"), 0u);
}

}  // namespace
