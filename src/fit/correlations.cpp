#include "fit/correlations.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "fit/incline_velocity_profile.hpp"
#include "fit/saturating_law.hpp"
#include "fit/power_law.hpp"
#include "fit/solid_fraction_law.hpp"

namespace fit {
namespace {

constexpr double kPi = 3.14159265358979323846;

using Selector = std::function<Measured(const RheologyPoint&)>;

// 1/q with the first-order standard error se/q^2.
Measured reciprocal(const Measured& q) { return {1.0 / q.mean, q.se / (q.mean * q.mean)}; }

std::vector<DataPoint> poolPoints(const std::vector<CaseData>& cases, const Selector& y_of, bool below_roi) {
  std::vector<DataPoint> points;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    auto add = [&](const std::vector<RheologyPoint>& set) {
      for (const RheologyPoint& p : set) {
        const Measured y = y_of(p);
        points.push_back({p.inertial_number.mean, y.mean, y.se, static_cast<int>(c)});
      }
    };
    add(cases[c].points);
    if (below_roi) add(cases[c].below_points);
  }
  return points;
}

template <class Model>
std::vector<CurvePoint> sampleCurve(const Model& model, const std::vector<double>& parameters,
                                    double x_lo, double x_hi, int samples, int group,
                                    double control) {
  std::vector<CurvePoint> curve;
  for (int k = 0; k < samples; ++k) {
    const double x = x_lo + (x_hi - x_lo) * k / (samples - 1);
    curve.push_back({x, model(parameters.data(), x, group), control});
  }
  return curve;
}

void validateSamples(int samples) {
  if (samples < 2) {
    throw std::invalid_argument("curve_samples " + std::to_string(samples) +
                                " must be >= 2");
  }
}

// The fit, or a failed result when the points are too few for the parameters (the
// one failure found before solving).
template <class Model>
FitResult fitOrRecordFailure(const Model& model, const std::vector<DataPoint>& points,
                             const FitSpec& spec) {
  try {
    return fitWeightedLeastSquares(model, points, spec);
  } catch (const InsufficientDataError& e) {
    FitResult r;
    r.name = spec.name;
    r.parameter_names = model.parameterNames();
    r.n_points = points.size();
    r.dof = static_cast<int>(points.size()) - Model::kNumParameters;
    r.status = FitStatus::kFailed;
    // The message names the fit ("fit 'jop': the filter ..."); the result names it already.
    const std::string what = e.what();
    const std::string prefix = "fit '" + spec.name + "': ";
    r.status_reason = what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
    return r;
  }
}

// The goodness of a fit that did not fail (fit/goodness_of_fit.hpp): model values at the
// points as the model saw them (`fitted`, its groups), cases as out.points_used has them.
template <class Model>
void addGoodness(FitOutcome& out, const Model& model, const std::vector<DataPoint>& fitted) {
  if (out.failed() || out.result.dof < 1) return;
  std::vector<double> values;
  for (const DataPoint& p : fitted) values.push_back(model(out.result.parameters.data(), p.x, p.group));
  out.goodness = assessGoodness(out.points_used, values, out.result.dof);
  out.residuals_z.clear();
  for (std::size_t k = 0; k < fitted.size(); ++k)
    out.residuals_z.push_back((out.points_used[k].y - values[k]) / out.points_used[k].se);
}

// The case jackknife of a fit with covariance (fit/error_models.hpp), on the points as
// the model saw them.
template <class Model>
void addCaseJackknife(FitOutcome& out, const Model& model, const std::vector<DataPoint>& fitted,
                      const FitSpec& spec) {
  if (out.result.status != FitStatus::kOk) return;  // held or singular: no refits to compare
  out.case_jackknife_se = caseJackknifeErrors(model, fitted, spec, out.result.parameters);
}

// Filter, fit, sample: the common path of every correlation in x = I.
template <class Model>
FitOutcome fitPointCorrelation(const Model& model, const ModelFitSettings& s,
                               const std::string& formula, const std::string& y_quantity,
                               const std::vector<CaseData>& cases, const Selector& y_of,
                               const CorrelationSettings& settings) {
  validate(s.filter, s.name);
  FitOutcome out;
  out.name = s.name;
  out.formula = formula;
  out.x_quantity = "I";
  out.y_quantity = y_quantity;
  out.filter = s.filter;
  out.filter_description = describe(s.filter, "I", y_quantity);
  FilteredPoints filtered = applyFilter(poolPoints(cases, y_of, s.below_region_of_interest), s.filter);
  out.filter_report = filtered.report;
  out.points_used = filtered.kept;
  for (const DataPoint& p : out.points_used) out.points_control.push_back(cases[p.group].control);

  FitSpec spec;
  spec.name = s.name;
  spec.filter_summary = out.filter_description + "; " + summarize(filtered.report);
  spec.initial_guess = s.initial_guess;
  spec.bounds = s.bounds;
  spec.options = settings.solver;
  out.result = fitOrRecordFailure(model, out.points_used, spec);
  if (out.failed()) return out;
  addGoodness(out, model, out.points_used);
  addCaseJackknife(out, model, out.points_used, spec);

  const auto [lo, hi] = std::minmax_element(
      out.points_used.begin(), out.points_used.end(),
      [](const DataPoint& a, const DataPoint& b) { return a.x < b.x; });
  out.curve = sampleCurve(model, out.result.parameters, lo->x, hi->x, settings.curve_samples, 0, 0.0);
  return out;
}

// A normal-stress ratio: the saturating form and its limit, the constant k (same points).
// The form is used only where the data place every one of its parameters inside its
// bounds (status ok); otherwise its shape is not determined by the data's range of I and
// the constant, which the data do determine, is used in its place.
std::vector<FitOutcome> fitStressRatio(const ModelFitSettings& s, const std::string& y_quantity,
                                       const std::vector<CaseData>& cases, const Selector& y_of,
                                       const CorrelationSettings& settings) {
  FitOutcome form = fitPointCorrelation(normalStressRatio(), s, y_quantity + " = k_0 + (k_inf - k_0)/(1 + I_k/I)",
                                        y_quantity, cases, y_of, settings);
  ModelFitSettings limit = s;  // k_inf's guess and bounds (index 1 of k_0, k_inf, I_k)
  limit.name = s.name + "_constant";
  limit.initial_guess = {s.initial_guess.at(1)};
  if (!s.bounds.empty()) limit.bounds = {s.bounds.at(1)};
  FitOutcome constant = fitPointCorrelation(ConstantLaw{}, limit, y_quantity + " = k", y_quantity, cases, y_of, settings);
  if (form.result.status == FitStatus::kOk) {
    constant.choice = "not used: the saturating form " + form.name + " has every parameter inside its bounds";
  } else if (!constant.failed()) {
    const std::string why = form.failed() ? "the form failed (" + form.result.status_reason + ")"
                                          : form.result.status_reason;
    form.replaced_by = constant.name;
    form.choice = "replaced by the constant " + constant.name + ": " + why;
    constant.replaces = form.name;
    constant.choice = "used in place of the saturating form " + form.name + ", which the data do not determine: " + why;
  }
  return {form, constant};
}

double meanSolidFraction(const CaseData& c) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const RheologyPoint& p : c.points) {
    if (std::isfinite(p.solid_fraction.mean)) {
      sum += p.solid_fraction.mean;
      ++n;
    }
  }
  if (n == 0) {
    throw std::runtime_error("profile fit: case '" + c.label +
                             "' has no finite solid fraction in its region of interest");
  }
  return sum / n;
}

std::string formatAngle(double angle_deg) {
  std::ostringstream text;
  text << angle_deg;
  return text.str();
}

// One profile fit over the cases `selected` (indices into cases): group k of the
// model is cases[selected[k]].
FitOutcome fitProfile(const std::string& name, const std::vector<CaseData>& cases,
                      const std::vector<std::size_t>& selected, double m,
                      const std::string& m_source, const CorrelationSettings& settings) {
  const ProfileFitSettings& s = settings.profile;
  validate(s.filter, name);
  InclineVelocityProfile model;
  model.m = m;
  model.gravity = settings.constants.gravity;
  model.diameter = settings.constants.diameter;

  FitOutcome out;
  out.name = name;
  out.formula =
      "v_x = 2/(3d) (m tan th)^(1/(2-n)) (g phi cos th)^(1/2) (H^1.5 - (H-y)^1.5)";
  out.x_quantity = "y";
  out.y_quantity = "v_x";
  out.filter = s.filter;
  out.filter_description = describe(s.filter, "y", "v_x") + ", y <= H per case";
  out.fixed_parameter_names = {"m"};
  out.fixed_parameter_values = {m};
  out.fixed_parameter_sources = {m_source};

  std::vector<DataPoint> pooled;
  std::vector<double> pooled_control;
  for (std::size_t k = 0; k < selected.size(); ++k) {
    const CaseData& c = cases[selected[k]];
    if (!(c.layer_height > 0.0)) {
      throw std::runtime_error("profile fit: case '" + c.label + "' has layer_height " +
                               std::to_string(c.layer_height) + ", allowed > 0");
    }
    model.conditions.push_back({c.control * kPi / 180.0, meanSolidFraction(c), c.layer_height});
    PointFilter case_filter = s.filter;
    case_filter.x_at_most = std::min(case_filter.x_at_most, c.layer_height);
    std::vector<DataPoint> raw;
    for (std::size_t j = 0; j < c.profile.height.size(); ++j) {
      raw.push_back({c.profile.height[j], c.profile.velocity_x[j].mean,
                     c.profile.velocity_x[j].se, static_cast<int>(k)});
    }
    FilteredPoints filtered = applyFilter(raw, case_filter);
    FilterReport& total = out.filter_report;
    total.n_input += filtered.report.n_input;
    total.n_kept += filtered.report.n_kept;
    total.n_invalid += filtered.report.n_invalid;
    total.n_below_range += filtered.report.n_below_range;
    total.n_above_range += filtered.report.n_above_range;
    total.n_se_too_large += filtered.report.n_se_too_large;
    for (const DataPoint& p : filtered.kept) {
      pooled.push_back(p);
      pooled_control.push_back(c.control);
    }
  }
  out.points_used = pooled;
  out.points_control = pooled_control;
  for (std::size_t k = 0; k < out.points_used.size(); ++k) {
    out.points_used[k].group = static_cast<int>(selected[out.points_used[k].group]);
  }
  if (!(m > 0.0)) {  // no admissible m: the profile is undetermined, nothing is substituted
    out.result.status = FitStatus::kFailed;
    out.result.status_reason = "undetermined: " + m_source;
    return out;
  }

  FitSpec spec;
  spec.name = name;
  spec.filter_summary = out.filter_description + "; " + summarize(out.filter_report);
  spec.initial_guess = {s.initial_n};
  spec.bounds = {s.n_bounds};
  spec.options = settings.solver;
  out.result = fitOrRecordFailure(model, pooled, spec);
  if (out.failed()) return out;
  addGoodness(out, model, pooled);
  addCaseJackknife(out, model, pooled, spec);

  for (std::size_t k = 0; k < selected.size(); ++k) {
    const CaseData& c = cases[selected[k]];
    std::vector<CurvePoint> part = sampleCurve(model, out.result.parameters, 0.0, c.layer_height,
                                               settings.curve_samples, static_cast<int>(k), c.control);
    out.curve.insert(out.curve.end(), part.begin(), part.end());
  }
  return out;
}

std::vector<CurvePoint> muFromEtaHat(double m, double n, double i_lo, double i_hi, int samples) {
  std::vector<CurvePoint> curve;
  for (int k = 0; k < samples; ++k) {
    const double i = i_lo + (i_hi - i_lo) * k / (samples - 1);
    curve.push_back({i, std::pow(i, 2.0 - n) / m, 0.0});  // Eq. mu_I_2
  }
  return curve;
}

void include(RangeSummary& range, double value) {
  if (!std::isfinite(value)) return;
  range.min = range.n_points == 0 ? value : std::min(range.min, value);
  range.max = range.n_points == 0 ? value : std::max(range.max, value);
  ++range.n_points;
}

const FitOutcome* findFit(const std::vector<FitOutcome>& fits, const std::string& name) {
  for (const FitOutcome& f : fits) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

DerivedPredictions derivePredictions(FlowFamily family, const std::vector<CaseData>& cases,
                                     const std::vector<FitOutcome>& fits,
                                     const CorrelationSettings& settings) {
  DerivedPredictions d;
  RangeSummary inertial;
  for (const CaseData& c : cases) {
    for (const RheologyPoint& p : c.points) {
      if (p.inertial_number.mean > 0.0) include(inertial, p.inertial_number.mean);
      include(d.reynolds_shear_roi, 1.0 / p.eta_hat.mean);
      const double length = family == FlowFamily::kBin ? c.control : c.layer_height;
      if (p.viscosity.mean > 0.0) {
        const double re = settings.constants.density * p.speed.mean * length / p.viscosity.mean;
        include(d.reynolds, re);
        if (re > 1.0) ++d.reynolds_above_one;
      }
    }
  }
  d.reynolds_length = family == FlowFamily::kBin ? "outlet width D_o" : "layer height H";
  const FitOutcome* eta_hat = findFit(fits, settings.eta_hat.name);
  if (eta_hat != nullptr && !eta_hat->failed()) {
    for (const DataPoint& p : eta_hat->points_used) include(d.reynolds_shear_fitted, p.y);
    d.m = eta_hat->result.parameters[0];
    d.n = eta_hat->result.parameters[1];
    if (inertial.n_points > 0) {
      d.has_mu_from_eta_hat = true;
      d.mu_from_eta_hat = muFromEtaHat(d.m, d.n, inertial.min, inertial.max, settings.curve_samples);
    }
  }
  const FitOutcome* joint = findFit(fits, "profile_joint");
  if (joint != nullptr && !joint->failed() && inertial.n_points > 0) {
    d.has_mu_from_profile = true;
    d.n_profile = joint->result.parameters[0];
    d.mu_from_profile = muFromEtaHat(joint->fixed_parameter_values[0], d.n_profile, inertial.min,
                                     inertial.max, settings.curve_samples);
  }
  return d;
}

}  // namespace

FlowFamily parseFlowFamily(const std::string& name) {
  if (name == "bin") return FlowFamily::kBin;
  if (name == "incline") return FlowFamily::kIncline;
  throw std::invalid_argument("family '" + name + "' is not one of: bin, incline");
}

std::vector<std::string> correlationParameterNames(const std::string& correlation) {
  if (correlation == "jop") return jopFriction().parameterNames();
  if (correlation == "eta_bar") return PowerLaw{"a", "b"}.parameterNames();
  if (correlation == "u_bar") return PowerLaw{"g", "h"}.parameterNames();
  if (correlation == "eta_hat") return PowerLaw{"m", "n"}.parameterNames();
  if (correlation == "phi") return SolidFractionLaw{}.parameterNames();
  if (correlation == "normal_stress") return normalStressRatio().parameterNames();
  throw std::invalid_argument("correlation '" + correlation +
                              "' is not one of: jop, eta_bar, u_bar, eta_hat, phi, normal_stress");
}

std::string toString(FlowFamily family) { return family == FlowFamily::kBin ? "bin" : "incline"; }

std::vector<FitOutcome> fitVelocityProfiles(const std::vector<CaseData>& cases, double m,
                                            const CorrelationSettings& settings,
                                            const std::string& m_source) {
  const ProfileFitSettings& s = settings.profile;
  std::vector<std::size_t> selected;
  std::vector<std::string> missing;
  if (s.angles_deg.empty()) {
    for (std::size_t c = 0; c < cases.size(); ++c) selected.push_back(c);
  }
  for (double angle : s.angles_deg) {
    std::size_t found = cases.size();
    for (std::size_t c = 0; c < cases.size(); ++c) {
      if (std::fabs(cases[c].control - angle) <= s.angle_tolerance_deg) found = c;
    }
    if (found == cases.size()) {
      missing.push_back(formatAngle(angle));
    } else {
      selected.push_back(found);
    }
  }
  std::vector<FitOutcome> out;
  if (selected.empty()) {
    std::string available;
    for (const CaseData& c : cases) available += " " + formatAngle(c.control);
    // The fit over no cases: no points, so a failed outcome that says why.
    FitOutcome none = fitProfile(s.joint ? "profile_joint" : "profile_per_angle", cases, {}, m,
                                 m_source, settings);
    none.result.status_reason =
        "none of the requested angles has data (available:" + available + ")";
    none.cases_missing = missing;
    return {none};
  }
  if (s.per_angle) {
    for (std::size_t c : selected) {
      out.push_back(fitProfile("profile_theta_" + formatAngle(cases[c].control), cases, {c}, m,
                               m_source, settings));
    }
  }
  if (s.joint) {
    out.push_back(fitProfile("profile_joint", cases, selected, m, m_source, settings));
  }
  for (FitOutcome& f : out) f.cases_missing = missing;
  return out;
}

CorrelationSet fitCorrelations(FlowFamily family, const std::vector<CaseData>& cases,
                               const CorrelationSettings& settings) {
  validateSamples(settings.curve_samples);
  CorrelationSet set;
  set.family = family;
  std::vector<FitOutcome>& fits = set.fits;
  if (settings.jop.enabled) {
    fits.push_back(fitPointCorrelation(jopFriction(), settings.jop,
                                       "mu = mu_s + (mu_m - mu_s)/(1 + I0/I)", "mu", cases,
                                       [](const RheologyPoint& p) { return p.friction; }, settings));
  }
  if (settings.eta_bar.enabled) {
    fits.push_back(fitPointCorrelation(PowerLaw{"a", "b"}, settings.eta_bar, "1/eta_bar = a I^b",
                                       "1/eta_bar", cases,
                                       [](const RheologyPoint& p) { return reciprocal(p.eta_bar); },
                                       settings));
  }
  if (settings.u_bar.enabled) {
    fits.push_back(fitPointCorrelation(PowerLaw{"g", "h"}, settings.u_bar, "u_bar^2 = g I^h",
                                       "u_bar^2", cases,
                                       [](const RheologyPoint& p) { return p.u_bar2; }, settings));
  }
  if (settings.eta_hat.enabled) {
    fits.push_back(fitPointCorrelation(PowerLaw{"m", "n"}, settings.eta_hat, "1/eta_hat = m I^n",
                                       "1/eta_hat", cases,
                                       [](const RheologyPoint& p) { return reciprocal(p.eta_hat); },
                                       settings));
  }
  for (const ModelFitSettings& phi : settings.phi) {
    if (!phi.enabled) continue;
    fits.push_back(fitPointCorrelation(SolidFractionLaw{}, phi, "phi = phi_m - r I^s", "phi", cases,
                                       [](const RheologyPoint& p) { return p.solid_fraction; },
                                       settings));
  }
  for (const auto& [ratio, y_name, y_of] :
       {std::tuple{&settings.normal_stress_y, std::string("P_y'/P"), Selector([](const RheologyPoint& p) { return p.normal_stress_y; })},
        std::tuple{&settings.normal_stress_z, std::string("P_z/P"), Selector([](const RheologyPoint& p) { return p.normal_stress_z; })}}) {
    if (!ratio->enabled) continue;
    const std::vector<FitOutcome> both = fitStressRatio(*ratio, y_name, cases, y_of, settings);
    fits.insert(fits.end(), both.begin(), both.end());
  }
  if (family == FlowFamily::kIncline && settings.profile.enabled) {
    // m comes from this family's own eta_hat fit, or the profile is undetermined.
    const FitOutcome* eta_hat = findFit(fits, settings.eta_hat.name);
    if (eta_hat == nullptr)
      throw std::invalid_argument("the incline profile needs the eta_hat fit's m: enable incline.eta_hat");
    double m = std::numeric_limits<double>::quiet_NaN();
    std::string m_source = "eta_hat fit";
    if (eta_hat->failed()) {
      m_source = "the eta_hat fit failed (" + eta_hat->result.status_reason + ")";
    } else if (!(eta_hat->result.parameters[0] > 0.0)) {
      m_source = "the eta_hat fit gave m <= 0";
    } else if (!(eta_hat->result.parameters[1] < 2.0)) {
      // The profile rests on mu = I^(2-n)/m (appendix): with n >= 2 that law's mu does
      // not rise with I, which gives no steady layer to fit.
      m_source = "the eta_hat fit gave n >= 2, whose mu(I) admits no steady layer";
    } else {
      m = eta_hat->result.parameters[0];
    }
    std::vector<FitOutcome> profiles = fitVelocityProfiles(cases, m, settings, m_source);
    fits.insert(fits.end(), profiles.begin(), profiles.end());
  }
  set.derived = derivePredictions(family, cases, fits, settings);
  return set;
}

double FitOutcome::reportedError(std::size_t k) const {
  const double within = k < result.standard_errors.size() ? result.standard_errors[k]
                                                          : std::numeric_limits<double>::quiet_NaN();
  const double cases = k < case_jackknife_se.size() ? case_jackknife_se[k] : std::numeric_limits<double>::quiet_NaN();
  return std::isfinite(cases) ? std::max(within, cases) : within;
}

}  // namespace fit
