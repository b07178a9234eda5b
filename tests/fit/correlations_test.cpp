// The family-level fits on synthetic cases built from known laws.
#include "fit/correlations.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "fit/incline_velocity_profile.hpp"

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Known laws for the synthetic data (values near the paper's inclined ones).
struct Truth {
  double mu_s = 0.36, mu_m = 0.62, i0 = 0.08;  // Jop
  double a = 3.0, b = 0.9;                     // 1/eta_bar = a I^b
  double g = 1.2, h = 0.5;                     // u_bar^2 = g I^h
  double m = 2.024, n = 1.922;                 // 1/eta_hat = m I^n
  double phi_m = 0.64, r = 0.077, s = 0.163;   // phi = phi_m - r I^s
};

// One ROI point per I value with relative noise `noise` on every quantity.
fit::RheologyPoint syntheticPoint(const Truth& t, double i, double noise, std::mt19937_64& rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  auto measured = [&](double exact) {
    return fit::Measured{exact * (1.0 + noise * unit(rng)), noise * std::fabs(exact)};
  };
  fit::RheologyPoint p;
  p.inertial_number = {i, 0.001 * i};
  p.friction = measured(t.mu_s + (t.mu_m - t.mu_s) / (1.0 + t.i0 / i));
  p.eta_bar = measured(1.0 / (t.a * std::pow(i, t.b)));
  p.u_bar2 = measured(t.g * std::pow(i, t.h));
  p.eta_hat = measured(1.0 / (t.m * std::pow(i, t.n)));
  p.solid_fraction = measured(t.phi_m - t.r * std::pow(i, t.s));
  p.speed = {0.5, 0.001};
  p.viscosity = {2.0, 0.01};  // Re = 1 * 0.5 * L / 2 = L/4
  return p;
}

fit::ModelFitSettings settingsFor(const std::string& name, std::vector<double> guess) {
  fit::ModelFitSettings s;
  s.name = name;
  s.filter.max_relative_se = 0.02;
  s.initial_guess = std::move(guess);
  return s;
}

fit::CorrelationSettings baseSettings() {
  fit::CorrelationSettings s;
  s.jop = settingsFor("jop", {0.3, 0.7, 0.1});
  s.eta_bar = settingsFor("eta_bar", {1.0, 1.0});
  s.u_bar = settingsFor("u_bar", {1.0, 1.0});
  s.eta_hat = settingsFor("eta_hat", {1.0, 1.5});
  s.eta_hat.filter.max_relative_se = 0.05;
  s.phi = {settingsFor("phi", {0.6, 0.1, 0.2})};
  return s;
}

const fit::FitOutcome& byName(const fit::CorrelationSet& set, const std::string& name) {
  for (const fit::FitOutcome& f : set.fits) {
    if (f.name == name) return f;
  }
  throw std::runtime_error("no fit " + name);
}

void expectWithin3Se(const fit::FitOutcome& f, const std::vector<double>& truth) {
  ASSERT_EQ(f.result.parameters.size(), truth.size()) << f.name;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    EXPECT_NEAR(f.result.parameters[k], truth[k], 3.0 * f.result.standard_errors[k])
        << f.name << " " << f.result.parameter_names[k];
  }
}

TEST(Correlations, BinFamilyPoolsOutletsAndAppliesRanges) {
  const Truth t;
  std::mt19937_64 rng(21);
  std::vector<fit::CaseData> cases;
  for (double outlet : {6.0, 7.0, 8.0}) {
    fit::CaseData c;
    c.label = "D_o=" + std::to_string(outlet);
    c.control = outlet;
    for (int k = 0; k < 30; ++k) c.points.push_back(syntheticPoint(t, 0.005 + 0.005 * k, 0.002, rng));
    cases.push_back(c);
  }
  fit::CorrelationSettings s = baseSettings();
  // limits between grid points: a point on a limit would fall by its last bit
  s.jop.filter.x_greater_than = 0.0225;  // I = 0.005, 0.010, 0.015, 0.020 excluded per outlet
  s.phi = {settingsFor("phi_low_I", {0.6, 0.1, 0.2}), settingsFor("phi_high_I", {0.6, 0.1, 0.2})};
  s.phi[0].filter.x_at_most = 0.0325;     // I = 0.005..0.030: 6 points per outlet
  s.phi[1].filter.x_greater_than = 0.0325;
  const fit::CorrelationSet set = fit::fitCorrelations(fit::FlowFamily::kBin, cases, s);

  ASSERT_EQ(set.fits.size(), 6u);  // jop, eta_bar, u_bar, eta_hat, two phi ranges; no profile
  const fit::FitOutcome& jop = byName(set, "jop");
  EXPECT_EQ(jop.filter_report.n_input, 90u);        // 3 outlets x 30 points
  EXPECT_EQ(jop.filter_report.n_below_range, 12u);  // 3 x 4 points with I <= 0.020
  EXPECT_EQ(jop.points_used.size(), 78u);           // 90 - 12
  expectWithin3Se(jop, {t.mu_s, t.mu_m, t.i0});
  expectWithin3Se(byName(set, "eta_bar"), {t.a, t.b});
  expectWithin3Se(byName(set, "u_bar"), {t.g, t.h});
  expectWithin3Se(byName(set, "eta_hat"), {t.m, t.n});
  EXPECT_EQ(byName(set, "phi_low_I").points_used.size(), 18u);   // 3 x 6 with I <= 0.03
  EXPECT_EQ(byName(set, "phi_high_I").points_used.size(), 72u);  // 90 - 18
  expectWithin3Se(byName(set, "phi_high_I"), {t.phi_m, t.r, t.s});
  EXPECT_DOUBLE_EQ(jop.points_control.front(), 6.0);  // the case column is the outlet width

  // Derived: Re = rho |v| D_o / eta = 0.5 * 8 / 2 = 2 at most, 0.5 * 6 / 2 = 1.5 at least.
  EXPECT_NEAR(set.derived.reynolds.max, 2.0, 1e-12);
  EXPECT_NEAR(set.derived.reynolds.min, 1.5, 1e-12);
  EXPECT_EQ(set.derived.reynolds_above_one, 90u);
  // Re_G = 1/eta_hat = m I^n over the eta_hat points, at most m 0.15^n ~ 0.057 (+ noise).
  EXPECT_NEAR(set.derived.reynolds_shear_fitted.max, t.m * std::pow(0.15, t.n), 0.01 * 0.057);
  ASSERT_TRUE(set.derived.has_mu_from_eta_hat);
  const fit::CurvePoint& last = set.derived.mu_from_eta_hat.back();
  EXPECT_NEAR(last.y, std::pow(last.x, 2.0 - set.derived.n) / set.derived.m, 1e-12);  // Eq. mu_I_2
}

TEST(Correlations, BelowRegionOfInterestPointsEnterOnlyTheFitsThatAskForThem) {
  // The ROI's points follow one phi(I) up to I = 0.2; the rows below it (the outlet) carry
  // the same law on to I = 1. Only the fit that asks for them sees them, and it recovers
  // the law over the whole range; the other fits are the ROI's alone.
  const Truth t;
  std::mt19937_64 rng(31);
  std::vector<fit::CaseData> cases(2);
  for (fit::CaseData& c : cases) {
    for (int k = 0; k < 20; ++k) c.points.push_back(syntheticPoint(t, 0.01 + 0.01 * k, 0.002, rng));
    for (int k = 0; k < 16; ++k) c.below_points.push_back(syntheticPoint(t, 0.25 + 0.05 * k, 0.002, rng));
  }
  fit::CorrelationSettings s = baseSettings();
  s.phi = {settingsFor("phi_roi", {0.6, 0.1, 0.2}), settingsFor("phi_to_outlet", {0.6, 0.1, 0.2})};
  s.phi[1].below_region_of_interest = true;
  const fit::CorrelationSet set = fit::fitCorrelations(fit::FlowFamily::kBin, cases, s);
  const fit::FitOutcome& roi = byName(set, "phi_roi");
  const fit::FitOutcome& outlet = byName(set, "phi_to_outlet");
  EXPECT_EQ(roi.filter_report.n_input, 40u);
  EXPECT_EQ(outlet.filter_report.n_input, 72u);  // 2 x (20 + 16)
  EXPECT_EQ(byName(set, "eta_hat").filter_report.n_input, 40u);
  double largest = 0.0;
  for (const fit::DataPoint& p : outlet.points_used) largest = std::max(largest, p.x);
  EXPECT_NEAR(largest, 1.0, 1e-9);
  expectWithin3Se(outlet, {t.phi_m, t.r, t.s});
}

TEST(Correlations, InclineProfileUsesFittedMAndRecoversN) {
  const Truth t;
  const double n_profile = 1.905;  // the paper's profile exponent, differs from t.n
  std::mt19937_64 rng(22);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<fit::CaseData> cases;
  for (double angle : {20.0, 21.0, 22.0, 22.5, 19.5}) {
    fit::CaseData c;
    c.label = "theta=" + std::to_string(angle);
    c.control = angle;
    c.layer_height = 20.0 + 2.0 * (angle - 20.0);  // 20, 22, 24, 25, 19: whole numbers
    for (int k = 0; k < 20; ++k) c.points.push_back(syntheticPoint(t, 0.01 + 0.005 * k, 0.002, rng));
    fit::InclineVelocityProfile exact;
    exact.m = t.m;
    exact.conditions = {{angle * kDeg, 0.0, c.layer_height}};
    double phi_sum = 0.0;
    for (const auto& p : c.points) phi_sum += p.solid_fraction.mean;
    exact.conditions[0].solid_fraction = phi_sum / c.points.size();  // the fit's constant phi
    for (double y = 0.5; y < c.layer_height + 3.0; y += 1.0) {
      const double v = exact(&n_profile, y, 0);
      c.profile.height.push_back(y);
      c.profile.velocity_x.push_back({v * (1.0 + 1e-4 * unit(rng)), 1e-4 * v});
    }
    cases.push_back(c);
  }
  fit::CorrelationSettings s = baseSettings();
  s.profile.angles_deg = {20.0, 21.0, 22.0, 22.5, 23.0};  // 23.0 has no case
  const fit::CorrelationSet set = fit::fitCorrelations(fit::FlowFamily::kIncline, cases, s);

  const fit::FitOutcome& eta_hat = byName(set, "eta_hat");
  const fit::FitOutcome& joint = byName(set, "profile_joint");
  EXPECT_EQ(joint.fixed_parameter_values[0], eta_hat.result.parameters[0]);  // m fixed to the fit
  EXPECT_EQ(joint.cases_missing, (std::vector<std::string>{"23"}));
  // The fitted m differs from t.m by noise (~1e-3 relative), which shifts n a little:
  // d n ~ (2 - n) dm/m ~ 1e-4, so 2e-3 is ample and far below |1.922 - 1.905|.
  EXPECT_NEAR(joint.result.parameters[0], n_profile, 2e-3);
  EXPECT_NEAR(byName(set, "profile_theta_22.5").result.parameters[0], n_profile, 2e-3);
  // Heights above H are excluded: y = 0.5, 1.5, .. < H + 3 puts H + 0.5, H + 1.5, H + 2.5 above H
  // for each of the 4 angles used.
  EXPECT_EQ(joint.filter_report.n_above_range, 12u);
  EXPECT_EQ(set.fits.size(), 5u + 4u + 1u);  // 5 point fits, 4 angles, joint
  EXPECT_TRUE(set.derived.has_mu_from_profile);
  EXPECT_EQ(set.derived.n_profile, joint.result.parameters[0]);
}

TEST(Correlations, FilterLeavingTooFewPointsFailsThatFitOnly) {
  const Truth t;
  std::mt19937_64 rng(23);
  fit::CaseData c;
  c.control = 6.0;
  for (int k = 0; k < 10; ++k) c.points.push_back(syntheticPoint(t, 0.01 + 0.01 * k, 0.002, rng));
  fit::CorrelationSettings s = baseSettings();
  s.jop.filter.x_greater_than = 0.08;  // keeps I = 0.09, 0.10 only: 2 < 3 + 1
  // phi over one decade of I with 10 points leaves phi_m, r, s nearly degenerate (the
  // constant-phi test covers that case); it is left out here.
  s.phi.clear();
  const fit::CorrelationSet set = fit::fitCorrelations(fit::FlowFamily::kBin, {c}, s);

  ASSERT_EQ(set.fits.size(), 4u);  // jop, eta_bar, u_bar, eta_hat: the failure is kept
  const fit::FitOutcome& jop = byName(set, "jop");
  EXPECT_TRUE(jop.failed());
  const std::string what = jop.result.status_reason;
  EXPECT_EQ(what.rfind("the filter (", 0), 0u) << what;  // the fit's name is not repeated
  EXPECT_NE(what.find("I > 0.08"), std::string::npos) << what;
  EXPECT_NE(what.find("kept 2 of 10"), std::string::npos) << what;
  EXPECT_EQ(jop.points_used.size(), 2u);       // the filtered points are still there
  EXPECT_EQ(jop.filter_report.n_below_range, 8u);  // I = 0.01 .. 0.08
  EXPECT_TRUE(jop.curve.empty());
  EXPECT_EQ(jop.result.parameter_names, (std::vector<std::string>{"mu_s", "mu_m", "I0"}));
  // The others use all 10 points and recover their laws.
  for (const char* name : {"eta_bar", "u_bar", "eta_hat"}) {
    EXPECT_EQ(byName(set, name).result.status, fit::FitStatus::kOk) << name;
  }
  expectWithin3Se(byName(set, "eta_bar"), {t.a, t.b});
  EXPECT_TRUE(set.derived.has_mu_from_eta_hat);  // eta_hat succeeded
}

TEST(Correlations, ConstantSolidFractionIsNotAnOkFitAndDoesNotThrow) {
  // phi = 0.6 at every I: phi = phi_m - r I^s is met by r = 0 with any s, so s is not
  // determined by the data (d phi / d s = -r I^s ln I = 0 at r = 0) and J^T J is singular.
  const Truth t;
  std::mt19937_64 rng(24);
  fit::CaseData c;
  c.control = 6.0;
  for (int k = 0; k < 20; ++k) {
    fit::RheologyPoint p = syntheticPoint(t, 0.01 + 0.005 * k, 0.002, rng);
    p.solid_fraction = {0.6, 0.0012};  // 0.2 % of 0.6
    c.points.push_back(p);
  }
  fit::CorrelationSettings s = baseSettings();
  fit::CorrelationSet set;
  ASSERT_NO_THROW(set = fit::fitCorrelations(fit::FlowFamily::kBin, {c}, s));
  const fit::FitOutcome& phi = byName(set, "phi");
  EXPECT_NE(phi.result.status, fit::FitStatus::kOk) << phi.result.status_reason;
  EXPECT_FALSE(phi.result.status_reason.empty());
  if (phi.result.status == fit::FitStatus::kOkNoCovariance) {
    EXPECT_TRUE(phi.result.standard_errors.empty());
    // The data fix phi_m - r I^s = 0.6 only: phi_m = 0.6 where r I^s vanishes.
    const double phi_m = phi.result.parameters[0], r = phi.result.parameters[1],
                 s_exp = phi.result.parameters[2];
    EXPECT_NEAR(phi_m - r * std::pow(0.05, s_exp), 0.6, 1e-6);
  }
  EXPECT_EQ(byName(set, "jop").result.status, fit::FitStatus::kOk);  // the others go on
}

namespace {

// An incline case at 21 deg, layer 20 d: ROI points from `t` (seed `seed`) and an exact
// velocity profile of the appendix's law with (m, n).
fit::CaseData inclineCaseWithExactProfile(const Truth& t, unsigned seed, double m, double n) {
  std::mt19937_64 rng(seed);
  fit::CaseData c;
  c.label = "theta=21";
  c.control = 21.0;
  c.layer_height = 20.0;
  for (int k = 0; k < 20; ++k) c.points.push_back(syntheticPoint(t, 0.01 + 0.005 * k, 0.002, rng));
  double phi_sum = 0.0;
  for (const auto& p : c.points) phi_sum += p.solid_fraction.mean;
  fit::InclineVelocityProfile exact;
  exact.m = m;
  exact.conditions = {{21.0 * kDeg, phi_sum / c.points.size(), c.layer_height}};
  for (double y = 0.5; y < c.layer_height; y += 1.0) {
    const double v = exact(&n, y, 0);
    c.profile.height.push_back(y);
    c.profile.velocity_x.push_back({v, 1e-4 * v});
  }
  return c;
}

}  // namespace

TEST(Correlations, ProfileIsUndeterminedWhenEtaHatFails) {
  const fit::CaseData c = inclineCaseWithExactProfile(Truth{}, 25, 2.5, 1.905);
  fit::CorrelationSettings s = baseSettings();
  s.eta_hat.filter.x_greater_than = 1.0;  // no I above 1: eta_hat fails
  s.profile.angles_deg = {21.0};
  const fit::CorrelationSet set = fit::fitCorrelations(fit::FlowFamily::kIncline, {c}, s);
  EXPECT_TRUE(byName(set, "eta_hat").failed());
  const fit::FitOutcome& joint = byName(set, "profile_joint");
  // no m of its own, and none substituted: the profile is reported undetermined
  ASSERT_TRUE(joint.failed());
  EXPECT_EQ(joint.result.status_reason.rfind("undetermined: the eta_hat fit failed", 0), 0u)
      << joint.result.status_reason;
  EXPECT_TRUE(std::isnan(joint.fixed_parameter_values[0]));
  EXPECT_TRUE(joint.curve.empty());
  EXPECT_FALSE(joint.points_used.empty());  // the data are still shown
  EXPECT_FALSE(set.derived.has_mu_from_eta_hat);
}

TEST(Correlations, ProfileIsUndeterminedWhenEtaHatGivesNAtLeastTwo) {
  // 1/eta_hat = m I^2.1: a law whose mu = I^(2-n)/m falls with I admits no steady layer.
  Truth t;
  t.n = 2.1;
  const fit::CaseData c = inclineCaseWithExactProfile(t, 27, 2.5, 1.905);
  fit::CorrelationSettings s = baseSettings();
  s.profile.angles_deg = {21.0};
  const fit::CorrelationSet set = fit::fitCorrelations(fit::FlowFamily::kIncline, {c}, s);
  const fit::FitOutcome& eta_hat = byName(set, "eta_hat");
  ASSERT_FALSE(eta_hat.failed()) << eta_hat.result.status_reason;
  EXPECT_GT(eta_hat.result.parameters[1], 2.0);
  const fit::FitOutcome& joint = byName(set, "profile_joint");
  ASSERT_TRUE(joint.failed());
  EXPECT_NE(joint.result.status_reason.find("n >= 2"), std::string::npos) << joint.result.status_reason;
}

TEST(Correlations, ProfileTakesTheEtaHatFitsOwnM) {
  // exact eta_hat data with m = 2.0 (Truth's) and an exact profile made with that m: the
  // profile holds the fitted m and returns n to solver precision
  const Truth t;
  const double n_profile = 1.905;
  const fit::CaseData c = inclineCaseWithExactProfile(t, 28, t.m, n_profile);
  fit::CorrelationSettings s = baseSettings();
  s.profile.angles_deg = {21.0};
  const fit::CorrelationSet set = fit::fitCorrelations(fit::FlowFamily::kIncline, {c}, s);
  const fit::FitOutcome& eta_hat = byName(set, "eta_hat");
  ASSERT_FALSE(eta_hat.failed()) << eta_hat.result.status_reason;
  const fit::FitOutcome& joint = byName(set, "profile_joint");
  ASSERT_FALSE(joint.failed()) << joint.result.status_reason;
  EXPECT_EQ(joint.fixed_parameter_values[0], eta_hat.result.parameters[0]);
  EXPECT_EQ(joint.fixed_parameter_sources[0], "eta_hat fit");
  EXPECT_NEAR(eta_hat.result.parameters[0], t.m, 0.05 * t.m);
}

TEST(Correlations, NoRequestedAngleGivesOneFailedProfileFit) {
  const Truth t;
  std::mt19937_64 rng(26);
  fit::CaseData c;
  c.control = 21.0;
  c.layer_height = 20.0;
  for (int k = 0; k < 20; ++k) c.points.push_back(syntheticPoint(t, 0.01 + 0.005 * k, 0.002, rng));
  fit::CorrelationSettings s = baseSettings();
  s.profile.angles_deg = {25.0};  // no case at 25 degrees
  const fit::CorrelationSet set = fit::fitCorrelations(fit::FlowFamily::kIncline, {c}, s);
  EXPECT_EQ(set.fits.size(), 5u + 1u);  // 5 point fits + the failed joint profile
  const fit::FitOutcome& joint = byName(set, "profile_joint");
  EXPECT_TRUE(joint.failed());
  EXPECT_NE(joint.result.status_reason.find("none of the requested angles"), std::string::npos)
      << joint.result.status_reason;
  EXPECT_EQ(joint.cases_missing, (std::vector<std::string>{"25"}));
  EXPECT_EQ(joint.fixed_parameter_sources[0], "eta_hat fit");  // eta_hat itself succeeded
}

}  // namespace

namespace {

// Four cases over the incline's range of I with P_y'/P = y(I) exactly, se 0.1 %.
std::vector<fit::CaseData> stressRatioCases(const std::function<double(double)>& y, double i_lo, double i_hi) {
  const Truth t;
  std::mt19937_64 rng(31);
  std::vector<fit::CaseData> cases(4);
  for (int c = 0; c < 4; ++c) {
    cases[c].control = 19.5 + c;
    for (int k = 0; k < 10; ++k) {
      const double i = i_lo * std::pow(i_hi / i_lo, (10.0 * c + k) / 39.0);
      fit::RheologyPoint p = syntheticPoint(t, i, 0.002, rng);
      p.normal_stress_y = {y(i), 1e-3 * y(i)};
      cases[c].points.push_back(p);
    }
  }
  return cases;
}

fit::CorrelationSettings withStressRatio() {
  fit::CorrelationSettings s = baseSettings();
  s.normal_stress_y = settingsFor("normal_stress_y", {1.0, 1.05, 0.01});
  s.normal_stress_y.bounds = {{0.5, 1.5}, {0.5, 1.5}, {1e-6, 10.0}};
  s.profile.enabled = false;  // the cases have no layer
  return s;
}

}  // namespace

TEST(Correlations, AStressRatioTheDataCannotShapeIsReplacedByItsConstant) {
  // P_y'/P falling along a line over I = 0.016-0.19, as the incline's does: the saturating
  // form meets a line only as I_k runs off to infinity, so it ends on I_k's bound.
  const auto line = [](double i) { return 1.045 - 0.03 * i; };
  const std::vector<fit::CaseData> cases = stressRatioCases(line, 0.016, 0.19);
  const fit::CorrelationSet set = fit::fitCorrelations(fit::FlowFamily::kIncline, cases, withStressRatio());
  const fit::FitOutcome& form = byName(set, "normal_stress_y");
  const fit::FitOutcome& constant = byName(set, "normal_stress_y_constant");
  EXPECT_NE(form.result.status, fit::FitStatus::kOk);
  EXPECT_EQ(form.replaced_by, "normal_stress_y_constant");
  EXPECT_EQ(constant.replaces, "normal_stress_y");
  EXPECT_NE(constant.choice.find("used in place of"), std::string::npos) << constant.choice;
  // the constant is the weighted mean of the points (weights 1/se^2)
  double sum_w = 0.0, sum_wy = 0.0;
  for (const fit::CaseData& c : cases)
    for (const fit::RheologyPoint& p : c.points) {
      const double w = 1.0 / (p.normal_stress_y.se * p.normal_stress_y.se);
      sum_w += w;
      sum_wy += w * p.normal_stress_y.mean;
    }
  ASSERT_EQ(constant.result.parameters.size(), 1u);
  EXPECT_NEAR(constant.result.parameters[0], sum_wy / sum_w, 1e-9);
  EXPECT_GT(constant.reportedError(0), 0.0);
}

TEST(Correlations, AStressRatioWithAShapeInRangeKeepsTheForm) {
  // k_0 = 1.01 rising to 1.05 about I_k = 0.03, seen over I = 0.003-1 on both sides of I_k
  const auto rising = [](double i) { return 1.01 + 0.04 / (1.0 + 0.03 / i); };
  const fit::CorrelationSet set =
      fit::fitCorrelations(fit::FlowFamily::kIncline, stressRatioCases(rising, 0.003, 1.0), withStressRatio());
  const fit::FitOutcome& form = byName(set, "normal_stress_y");
  EXPECT_EQ(form.result.status, fit::FitStatus::kOk) << form.result.status_reason;
  EXPECT_TRUE(form.replaced_by.empty());
  EXPECT_NEAR(form.result.parameters[2], 0.03, 1e-4);
  EXPECT_TRUE(byName(set, "normal_stress_y_constant").replaces.empty());
  EXPECT_EQ(byName(set, "normal_stress_y_constant").choice.rfind("not used", 0), 0u);
}
