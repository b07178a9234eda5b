// The deviation diagnosis on small known inputs: an ROI maximum peeled row by row from
// the region's edges, a noisy range beside its binned trend, a published curve beside a
// fitted one, and the cause each rule gives (region, protocol, statistics, undetermined).
#include "plot/deviation_diagnosis.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

// rows y = 1, 2, 3 of two boxes each, values `per_row`; one box outside the region
// (y = 0) holds 9, which no rule may see.
plot::CaseRoi threeRows(const std::vector<double>& per_row, double control) {
  plot::CaseRoi c;
  c.control = control;
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 2; ++col) {
      c.roi.push_back(row == 0 ? 0 : 1);
      c.x.push_back(col);
      c.y.push_back(row);
      c.mean["I"].push_back(row == 0 ? 9.0 : per_row[static_cast<std::size_t>(row - 1)] - 0.01 * col);
    }
  }
  return c;
}

double iOf(const std::map<std::string, double>& p) { return p.at("I"); }

plot::Comparison upperBound(const std::string& name, const std::string& source, double bound, double reproduced) {
  plot::Comparison c;
  c.claim.name = name;
  c.claim.source = source;
  c.claim.description = name;
  c.claim.claim.kind = plot::ClaimKind::kUpperBound;
  c.claim.claim.value = bound;
  c.reproduced = {reproduced, std::nan(""), reproduced, reproduced};
  c.verdict = plot::compareWithPublished(c.claim.claim, c.reproduced);
  return c;
}

TEST(PeelRoiEdges, DropsRowsFromEachEdgeOfEveryCase) {
  const plot::EdgePeeling e = plot::peelRoiEdges({threeRows({0.5, 0.3, 0.2}, 8.0), threeRows({0.1, 0.1, 0.4}, 6.0)}, iOf);
  EXPECT_DOUBLE_EQ(e.max, 0.5);
  EXPECT_EQ(e.max_row_from_bottom, 0);
  EXPECT_EQ(e.max_row_from_top, 2);
  EXPECT_DOUBLE_EQ(e.max_control, 8.0);
  EXPECT_DOUBLE_EQ(e.max_x, 0.0);
  EXPECT_DOUBLE_EQ(e.max_y, 1.0);
  ASSERT_EQ(e.without_lowest.size(), 3u);
  EXPECT_DOUBLE_EQ(e.without_lowest[0], 0.4);  // case 6's top row is left
  EXPECT_DOUBLE_EQ(e.without_lowest[1], 0.4);
  EXPECT_TRUE(std::isnan(e.without_lowest[2]));  // three rows dropped leave nothing
  EXPECT_DOUBLE_EQ(e.without_highest[0], 0.5);
  EXPECT_DOUBLE_EQ(e.without_highest[1], 0.5);
  ASSERT_EQ(e.case_max.size(), 2u);
  EXPECT_DOUBLE_EQ(e.case_max[1].second, 0.4);
  EXPECT_EQ(e.boxes, 12u);
}

TEST(BinnedTrend, BinMeansRemoveAlternatingScatter) {
  plot::CaseRoi c;
  for (int k = 0; k < 100; ++k) {
    const double i = 0.0002 * (k + 1);
    c.roi.push_back(1);
    c.mean["I"].push_back(i);
    c.mean["mu"].push_back(0.1 + 10.0 * i + (k % 2 ? 0.05 : -0.05));
    c.se["mu"].push_back(0.05);
  }
  c.roi.push_back(1);  // beyond the I window
  c.mean["I"].push_back(0.5);
  c.mean["mu"].push_back(3.0);
  c.se["mu"].push_back(0.05);
  const plot::BinnedTrend t = plot::binnedTrend({c}, "mu", -1.0, 0.02, 10);
  EXPECT_EQ(t.boxes, 100u);
  EXPECT_NEAR(t.box_min, 0.1 + 10 * 0.0002 - 0.05, 1e-12);
  EXPECT_NEAR(t.box_max, 0.1 + 10 * 0.02 + 0.05, 1e-12);
  EXPECT_NEAR(t.median_se, 0.05, 1e-15);
  // each bin of ten holds five of each sign: its mean is the trend at the bin's mean I
  EXPECT_NEAR(t.trend_min, 0.1 + 10 * 0.0002 * 5.5, 1e-12);
  EXPECT_NEAR(t.trend_max, 0.1 + 10 * 0.0002 * 95.5, 1e-12);
  EXPECT_NEAR(t.trend_min_i_lo, 0.0002, 1e-15);
  EXPECT_NEAR(t.trend_max_i_hi, 0.02, 1e-15);
}

TEST(CurveAgreement, AShiftedCurveDiffersByTheShift) {
  const plot::Model phi = plot::modelOfFit("phi_high_I");
  ASSERT_TRUE(phi);
  std::vector<io::FitPoint> points;
  const std::vector<double> p = {0.64, 0.08, 0.4};
  for (int k = 1; k <= 20; ++k) points.push_back({0.01 * k, phi(0.01 * k, p), 0.003, 6.0});
  const plot::CurveAgreement same = plot::curveAgreement(points, phi, p, p);
  EXPECT_DOUBLE_EQ(same.max_difference, 0.0);
  EXPECT_DOUBLE_EQ(same.chi2dof_published, 0.0);
  const plot::CurveAgreement shifted = plot::curveAgreement(points, phi, p, {0.641, 0.08, 0.4});
  EXPECT_NEAR(shifted.max_difference, 0.001, 1e-12);
  EXPECT_NEAR(shifted.chi2dof_published, 20 * std::pow(0.001 / 0.003, 2) / 17, 1e-9);
  EXPECT_NEAR(shifted.median_se, 0.003, 1e-15);
  EXPECT_DOUBLE_EQ(shifted.x_min, 0.01);
  EXPECT_DOUBLE_EQ(shifted.x_max, 0.2);
  EXPECT_FALSE(plot::modelOfFit("jop"));
}

TEST(DiagnoseDeviations, NamesTheCauseEachRuleMeasures) {
  plot::ReportData data;
  data.bin_roi = {threeRows({0.2, 0.12, 0.1}, 8.0)};            // only the lowest row beyond 0.15
  data.incline_roi = {threeRows({0.17, 0.17, 0.18}, 22.5)};     // every row beyond it
  data.fits_bin = nlohmann::json::parse(R"({"fits": {"eta_bar": {"status": "failed",
      "reason": "the filter left 0 of 10 points"}}})");
  plot::DiagnosisInputs in;
  in.data = &data;
  in.literal_incline_roi = {threeRows({0.05, 0.06, 0.07}, 22.5)};
  plot::Comparison failed_fit = upperBound("eta_bar_a", "bin.eta_bar.a", 1.0, std::nan(""));
  const std::vector<plot::Comparison> rows = {upperBound("bin_I_max", "bin.I_max", 0.15, 0.2),
                                              upperBound("incline_I_max", "incline.I_max", 0.15, 0.18),
                                              upperBound("passes", "bin.I_max", 0.5, 0.2), failed_fit,
                                              upperBound("other", "bin.unknown", 0.1, 0.2)};
  const std::vector<plot::DeviationDiagnosis> d = plot::diagnoseDeviations(rows, in);
  ASSERT_EQ(d.size(), 4u);  // the passing claim has no row
  EXPECT_EQ(d[0].claim, "bin_I_max");
  EXPECT_EQ(d[0].cause.rfind("region of interest: only its lowest row", 0), 0u) << d[0].cause;
  EXPECT_EQ(d[1].cause.rfind("protocol", 0), 0u) << d[1].cause;
  EXPECT_NE(d[1].measurement.find("6 of 6 boxes"), std::string::npos) << d[1].measurement;
  EXPECT_EQ(d[2].cause, "not determined by the data");
  EXPECT_EQ(d[2].measurement, "the filter left 0 of 10 points");
  EXPECT_EQ(d[3].cause, "not diagnosed");
  plot::Comparison rate;  // a measured value 1.5 of its own standard errors off
  rate.claim = {"rate", "mass_rate_D6", "rate", "", {plot::ClaimKind::kValue, 47.0, 0, 0, 0, 0.01}};
  rate.reproduced = {46.1, 0.6, std::nan(""), std::nan("")};
  rate.verdict = plot::compareWithPublished(rate.claim.claim, rate.reproduced);
  const std::vector<plot::DeviationDiagnosis> r = plot::diagnoseDeviations({rate}, in);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].cause.rfind("statistics", 0), 0u) << r[0].measurement;
  rate.reproduced.standard_error = 0.2;  // now 4.5 of them
  EXPECT_EQ(plot::diagnoseDeviations({rate}, in)[0].cause.rfind("not diagnosed", 0), 0u);
  in.literal_incline_roi.clear();
  EXPECT_NE(plot::diagnoseDeviations(rows, in)[1].cause.find("not run"), std::string::npos);
}

TEST(DiagnoseDeviations, RangeByItsBinnedTrendAndParametersByTheirCurve) {
  plot::ReportData data;
  plot::CaseRoi c;  // a trend 0.60-0.64 along I, single boxes 0.05 off it, alternating in sign
  for (int k = 0; k < 40; ++k) {
    c.roi.push_back(1);
    c.mean["I"].push_back(0.0005 * (k + 1));
    c.mean["phi"].push_back(0.60 + 0.04 * k / 39.0 + (k % 2 ? 0.05 : -0.05));
    c.se["phi"].push_back(0.01);
  }
  data.bin_roi = {c};
  data.fits_bin = nlohmann::json::parse(R"({"fits": {"phi_high_I": {"status": "ok", "x": "I",
      "parameter_names": ["phi_m", "r", "s"],
      "params": {"phi_m": {"value": 0.62}, "r": {"value": 0.08}, "s": {"value": 0.4}}}}})");
  plot::DiagnosisInputs in;
  in.data = &data;
  for (int k = 1; k <= 10; ++k) in.fit_points["bin.phi_high_I"].push_back({0.03 + 0.015 * k, 0.6, 0.005, 6.0});
  auto valueClaim = [](const std::string& name, const std::string& source, double published, double reproduced) {
    plot::Comparison v;
    v.claim = {name, source, name, "", {plot::ClaimKind::kValue, published, 0, 0, 0.01, 0}};
    v.reproduced = {reproduced, 0.01, std::nan(""), std::nan("")};
    v.verdict = plot::compareWithPublished(v.claim.claim, v.reproduced);
    return v;
  };
  plot::Comparison range;
  range.claim = {"phi_low_I", "bin.phi_range_I_at_most_0.03", "phi", "", {plot::ClaimKind::kRange, 0, 0.60, 0.64, 0.015, 0}};
  range.reproduced = {std::nan(""), std::nan(""), 0.58, 0.68};
  range.verdict = plot::compareWithPublished(range.claim.claim, range.reproduced);
  // published phi_m 0.621 with the fitted r, s: the curves differ by 0.001 < median se 0.005
  std::vector<plot::Comparison> rows = {range, valueClaim("pm", "bin.phi_high_I.phi_m", 0.621, 0.62),
                                        valueClaim("r", "bin.phi_high_I.r", 0.08, 0.08),
                                        valueClaim("s", "bin.phi_high_I.s", 0.4, 0.4)};
  rows[1].verdict.passed = false;  // judged a deviation, whatever the tolerance says
  std::vector<plot::DeviationDiagnosis> d = plot::diagnoseDeviations(rows, in);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].cause.rfind("statistics", 0), 0u) << d[0].measurement;
  EXPECT_EQ(d[1].cause.rfind("not determined by the data", 0), 0u) << d[1].measurement;
  rows[1] = valueClaim("pm", "bin.phi_high_I.phi_m", 0.66, 0.62);  // 0.04 apart: beyond se
  d = plot::diagnoseDeviations(rows, in);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[1].cause.rfind("the data", 0), 0u) << d[1].measurement;
}

}  // namespace
