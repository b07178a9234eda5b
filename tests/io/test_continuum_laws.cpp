// The continuum's law read from a family's fits file: the normal-stress ratio the fit stage
// chose, the saturating form or the constant that replaces it, with its covariance.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "io/continuum_laws.hpp"
#include "scratch_dir.hpp"

namespace {

using nlohmann::json;

json param(double value, double se) { return {{"value", value}, {"se", se}, {"at_bound", nullptr}}; }

// An incline fits file with eta_hat, phi and P_y'/P as the saturating form and its constant,
// the constant's points over I = 0.02-0.2; `replaced` says whether the constant replaces the form.
std::string writeInclineFits(const std::string& dir, bool replaced) {
  const std::string points = dir + "/ratio_points.dat";
  std::ofstream(points) << "# I P_y'/P se case\n0.02 1.04 0.01 19.5\n0.2 1.045 0.01 22.5\n";
  json fits;
  fits["eta_hat"] = {{"status", "ok"},
                     {"parameter_names", {"m", "n"}},
                     {"params", {{"m", param(2.0, 0.02)}, {"n", param(1.92, 0.003)}}},
                     {"covariance", {{4e-4, 0.0}, {0.0, 9e-6}}}};
  fits["phi"] = {{"status", "ok"},
                 {"parameter_names", {"phi_m", "r", "s"}},
                 {"params", {{"phi_m", param(0.64, 0.01)}, {"r", param(0.08, 0.01)}, {"s", param(0.2, 0.01)}}}};
  fits["normal_stress_y"] = {{"status", replaced ? "ok_at_bound" : "ok"},
                             {"parameter_names", {"k_0", "k_inf", "I_k"}},
                             {"params", {{"k_0", param(1.01, 0.002)}, {"k_inf", param(1.05, 0.003)}, {"I_k", param(0.03, 0.01)}}},
                             {"covariance", {{4e-6, 0.0, 0.0}, {0.0, 9e-6, 0.0}, {0.0, 0.0, 1e-4}}},
                             {"replaced_by", replaced ? json("normal_stress_y_constant") : json(nullptr)}};
  fits["normal_stress_y_constant"] = {{"status", "ok"},
                                      {"parameter_names", {"k"}},
                                      {"params", {{"k", param(1.042, 0.0015)}}},
                                      {"covariance", {{1e-6}}},
                                      {"points_file", points},
                                      {"replaces", replaced ? json("normal_stress_y") : json(nullptr)}};
  const std::string path = dir + "/incline.json";
  std::ofstream(path) << json{{"family", "incline"}, {"fits", fits}}.dump();
  return path;
}

io::Laws inclineLaws(bool replaced) {
  io::Laws laws;
  io::applyFits(writeInclineFits(scratch(), replaced),
                {{"constants", {{"density", 1.0}, {"diameter", 1.0}, {"gravity", 1.0}}}}, &laws);
  return laws;
}

TEST(ContinuumLaws, TheConstantThatReplacesARatioFormIsTheLawsRatioAtEveryI) {
  const io::Laws laws = inclineLaws(true);
  ASSERT_TRUE(laws.incline.law) << laws.incline.why;
  const continuum::StressRatioLaw& k = laws.incline.law->normal_stress_y;
  EXPECT_EQ(k.k_0, 1.042);
  EXPECT_EQ(k.k_inf, 1.042);
  for (double i : {1e-3, 0.05, 0.5}) EXPECT_DOUBLE_EQ(continuum::stressRatio(k, i), 1.042);
  EXPECT_DOUBLE_EQ(k.held_below, 0.02);  // held outside the constant's own points
  EXPECT_DOUBLE_EQ(k.held_above, 0.2);
  // k moves k_0 and k_inf together: its variance in all four cells, after eta_hat's m, n
  const continuum::LawCovariance& c = laws.incline.covariance;
  ASSERT_EQ(c.parameters.size(), 4u);
  EXPECT_EQ(c.parameters[2], continuum::LawParameter::kRatioYK0);
  EXPECT_EQ(c.parameters[3], continuum::LawParameter::kRatioYKInf);
  for (int a = 2; a < 4; ++a)
    for (int b = 2; b < 4; ++b) EXPECT_NEAR(c.covariance(a, b), 0.0015 * 0.0015, 1e-15);
  EXPECT_EQ(c.covariance(0, 2), 0.0);
}

TEST(ContinuumLaws, ARatioFormInsideItsBoundsIsTheLawsRatio) {
  const io::Laws laws = inclineLaws(false);
  ASSERT_TRUE(laws.incline.law) << laws.incline.why;
  const continuum::StressRatioLaw& k = laws.incline.law->normal_stress_y;
  EXPECT_EQ(k.k_0, 1.01);
  EXPECT_EQ(k.k_inf, 1.05);
  EXPECT_EQ(k.I_k, 0.03);
  ASSERT_EQ(laws.incline.covariance.parameters.size(), 5u);  // m, n, k_0, k_inf, I_k
  EXPECT_EQ(laws.incline.covariance.parameters[4], continuum::LawParameter::kRatioYIk);
}

}  // namespace
