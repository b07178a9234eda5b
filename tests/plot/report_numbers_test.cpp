// The report's numbers on small known inputs: ROI statistics over the points inside
// the region and an I window, a fit parameter with its bound and poor verdict, and
// every key reproducedNumbers gives a claim to name.
#include "plot/report_numbers.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

// Two cases of 4 points; the last point of each lies outside the region of interest.
std::vector<plot::CaseRoi> twoCases() {
  plot::CaseRoi a, b;
  a.roi = {1, 1, 1, 0};
  a.mean["I"] = {0.01, 0.02, 0.05, 0.001};
  a.mean["mu"] = {0.2, 0.3, 0.4, 9.0};
  b.roi = {1, 1, 0, 1};
  b.mean["I"] = {0.015, 0.1, 0.01, 0.03};
  b.mean["mu"] = {0.25, 0.5, 9.0, std::nan("")};
  return {a, b};
}

double muOf(const std::map<std::string, double>& p) { return p.at("mu"); }

TEST(RoiStats, CountsOnlyRegionPointsWithFiniteValues) {
  const plot::RoiStats s = plot::roiStats(twoCases(), muOf);
  EXPECT_EQ(s.count, 5u);  // 3 of a, 2 finite of b; the 9.0s lie outside the region
  EXPECT_DOUBLE_EQ(s.min, 0.2);
  EXPECT_DOUBLE_EQ(s.max, 0.5);
  EXPECT_NEAR(s.mean, (0.2 + 0.3 + 0.4 + 0.25 + 0.5) / 5, 1e-15);
}

TEST(RoiStats, TheIWindowIsOpenBelowAndClosedAbove) {
  const plot::RoiStats s = plot::roiStats(twoCases(), muOf, 0.01, 0.02);  // I in (0.01, 0.02]
  EXPECT_EQ(s.count, 2u);                                                 // 0.02 (a) and 0.015 (b)
  EXPECT_DOUBLE_EQ(s.min, 0.25);
  EXPECT_DOUBLE_EQ(s.max, 0.3);
  EXPECT_EQ(plot::roiStats(twoCases(), muOf, 1.0, 2.0).count, 0u);
  EXPECT_TRUE(std::isnan(plot::roiStats(twoCases(), muOf, 1.0, 2.0).mean));
}

nlohmann::json someFits() {
  return nlohmann::json::parse(R"({"fits": {
    "jop": {"params": {"mu_s": {"value": 0.38, "se": 0.01}, "I0": {"value": 0.3, "se": null, "at_bound": "upper"}},
            "goodness": {"good": false, "verdict": "poor: chi2/dof 9.1 > 1.9"}},
    "profile_theta_19.5": {"params": {"n": {"value": 1.5, "se": 0.2}}, "goodness": {"good": true, "verdict": "good"}}},
    "derived": {"reynolds": {"min": 0.5, "max": 12.0}}})");
}

TEST(FitParameter, ValueSeBoundAndPoorVerdict) {
  const nlohmann::json fits = someFits();
  const plot::ReproducedNumber mu_s = plot::fitParameter(fits, "jop", "mu_s");
  EXPECT_DOUBLE_EQ(mu_s.value, 0.38);
  EXPECT_DOUBLE_EQ(mu_s.standard_error, 0.01);
  EXPECT_EQ(mu_s.bound, "");
  EXPECT_EQ(mu_s.fit_quality, "poor: chi2/dof 9.1 > 1.9");
  const plot::ReproducedNumber i0 = plot::fitParameter(fits, "jop", "I0");
  EXPECT_EQ(i0.bound, "upper");
  EXPECT_TRUE(std::isnan(i0.standard_error));
  // a fit name with a dot is found whole; a good fit has no quality note
  const plot::ReproducedNumber n = plot::fitParameter(fits, "profile_theta_19.5", "n");
  EXPECT_DOUBLE_EQ(n.value, 1.5);
  EXPECT_EQ(n.fit_quality, "");
  EXPECT_TRUE(std::isnan(plot::fitParameter(fits, "jop", "missing").value));
  EXPECT_TRUE(std::isnan(plot::fitParameter(fits, "no_such_fit", "n").value));
}

TEST(ReproducedNumbers, EveryKeyFromAKnownInput) {
  plot::ReportData d;
  d.bin_flows = {{6.0, 47.0, 0.2, 30.5}, {7.5, 60.0, 0.3, 31.0}};
  d.fits_bin = someFits();
  d.fits_incline = nlohmann::json::object();
  plot::CaseRoi c;
  c.roi = {1, 1, 0};
  c.mean["I"] = {0.01, 0.04, 0.02};
  for (const std::string& q : plot::binRoiQuantities()) c.mean[q] = {1.0, 3.0, 100.0};
  c.mean["P_y"] = {2.0, 2.0, 1.0};
  d.bin_roi = {c};
  d.incline_roi = {c};
  const auto r = plot::reproducedNumbers(d);
  EXPECT_DOUBLE_EQ(r.at("mass_rate_D6").value, 47.0);
  EXPECT_DOUBLE_EQ(r.at("mass_rate_D6").standard_error, 0.2);
  EXPECT_DOUBLE_EQ(r.at("mass_rate_D7.5").value, 60.0);
  EXPECT_DOUBLE_EQ(r.at("free_surface_D7.5").value, 31.0);
  EXPECT_DOUBLE_EQ(r.at("bin.jop.mu_s").value, 0.38);
  EXPECT_DOUBLE_EQ(r.at("bin.Re_max").value, 12.0);
  EXPECT_DOUBLE_EQ(r.at("bin.Re_max").min, 0.5);
  EXPECT_EQ(r.count("incline.Re_max"), 0u);  // a family without fits gives no fit numbers
  EXPECT_DOUBLE_EQ(r.at("bin.I_max").value, 0.04);         // the third point lies outside
  EXPECT_DOUBLE_EQ(r.at("bin.mu_range_I_below_0.02").min, 1.0);
  EXPECT_DOUBLE_EQ(r.at("bin.mu_range_I_below_0.02").max, 1.0);
  EXPECT_TRUE(std::isnan(r.at("bin.mu_range_I_below_0.02").value));
  EXPECT_DOUBLE_EQ(r.at("bin.phi_range_I_at_most_0.03").max, 1.0);
  EXPECT_DOUBLE_EQ(r.at("bin.N1_mean").value, 2.0);
  EXPECT_DOUBLE_EQ(r.at("bin.P_x_over_P_y_mean").value, (0.5 + 1.5) / 2);
  EXPECT_DOUBLE_EQ(r.at("incline.I_max").value, 0.04);
}

}  // namespace
