// The paper's whole set of rheological fits for one flow family (Sec. III.C,
// appendix; doc/DESIGN.md Sec. 6), on the region-of-interest points of all its cases pooled
// (bin: all outlets; incline: all angles):
//   jop      mu = mu_s + (mu_m - mu_s)/(1 + I_0/I)          (Eq. jop)
//   eta_bar  1/eta_bar = a I^b                              (Eq. eta_I)
//   u_bar    u_bar^2 = g I^h                                (Eq. PI)
//   eta_hat  1/eta_hat = m I^n                              (Eq. eta_I_1)
//   phi_*    phi = phi_m - r I^s, one fit per I range        (Eq. phi, Table 1)
//   normal_stress_y, _z  P_y'/P, P_z/P = k_0 + (k_inf - k_0)/(1 + I_k/I): the normal
//            stresses beside mu that the continuum needs (doc/DESIGN.md Sec. 10; not in the paper),
//            each beside its constant limit k ("<name>_constant"); the constant replaces the
//            form wherever the form leaves a parameter on a bound (the data's I do not place it)
//   profile  v_x(y) of the appendix, m fixed, n fitted, per angle and jointly (Eq. xvel_fit)
// and the predictions the paper draws from them: mu = I^(2-n)/m (Eq. mu_I_2),
// the range of Re_G = 1/eta_hat and the bound on Re = rho v L / eta.
// A fit that cannot be done (too few points after its filter, no usable solution, a
// singular covariance without convergence) is an outcome with result.status kFailed
// and the reason, beside the others; only unusable settings or input data throw.
// The profile fits take m from the family's own eta_hat fit; where that fit failed or
// gave no admissible m (m <= 0, n >= 2) they are undetermined (status failed, reason
// "undetermined: ..."): no published value is substituted.
// The reciprocals 1/eta_bar and 1/eta_hat carry the standard error se/mean^2 (first
// order), so their relative standard error equals that of eta_bar and eta_hat.
#pragma once
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "fit/data_filter.hpp"
#include "fit/error_models.hpp"
#include "fit/goodness_of_fit.hpp"
#include "fit/least_squares.hpp"

namespace fit {

enum class FlowFamily { kBin, kIncline };
FlowFamily parseFlowFamily(const std::string& name);  // "bin" | "incline"
std::string toString(FlowFamily family);

struct Measured {
  double mean = std::numeric_limits<double>::quiet_NaN();
  double se = std::numeric_limits<double>::quiet_NaN();
};

// One grid point of the region of interest, in the transformed frame (doc/DESIGN.md Sec. 5).
struct RheologyPoint {
  Measured inertial_number;  // I
  Measured friction;         // mu
  Measured eta_bar;          // eta/(rho u d)
  Measured u_bar2;           // u^2/(P/rho)
  Measured eta_hat;          // eta/(rho gdot d^2)
  Measured solid_fraction;   // phi
  Measured speed;            // |v|
  Measured viscosity;        // eta
  Measured normal_stress_y;  // P_y'/P
  Measured normal_stress_z;  // P_z/P
};

// v_x(y) averaged over x at each height; y measured from the top of the base.
struct VelocityProfile {
  std::vector<double> height;
  std::vector<Measured> velocity_x;
};

struct CaseData {
  std::string label;                 // "D_o=6", "theta=21.5"
  double control = 0.0;              // the outlet width D_o (bin) or the angle in degrees (incline)
  double layer_height = 0.0;         // H = free surface - base height
  std::vector<RheologyPoint> points; // region of interest only
  // The rows between the base and the region of interest (bin: the outlet's rows, where
  // the grains dilate and I rises past the ROI's range), for fits that ask for them.
  std::vector<RheologyPoint> below_points;
  VelocityProfile profile;           // incline; may be empty for bin
};

struct ModelFitSettings {
  std::string name;  // the key in the report and in file names
  bool enabled = true;
  PointFilter filter;
  std::vector<double> initial_guess;
  std::vector<ParameterBound> bounds;  // empty: unbounded
  bool below_region_of_interest = false;  // also the cases' below_points
};

inline ModelFitSettings disabledFit(const std::string& name) {
  ModelFitSettings s;
  s.name = name;
  s.enabled = false;
  return s;
}

struct ProfileFitSettings {
  bool enabled = true;
  std::vector<double> angles_deg;  // empty: every case of the family
  double angle_tolerance_deg = 1e-6;
  PointFilter filter;          // x = height above the base, y = v_x; heights above H always go
  double initial_n = 1.9;
  ParameterBound n_bounds{1.0, 1.999};  // 1/(2-n) needs n < 2
  bool per_angle = true;
  bool joint = true;
};

struct PhysicalConstants {
  double gravity = 1.0;
  double diameter = 1.0;
  double density = 1.0;
};

struct CorrelationSettings {
  ModelFitSettings jop, eta_bar, u_bar, eta_hat;
  std::vector<ModelFitSettings> phi;  // one per I range (incline: one; bin: I <= 0.03, I > 0.03)
  // optional: fitted only when the settings give them
  ModelFitSettings normal_stress_y = disabledFit("normal_stress_y");
  ModelFitSettings normal_stress_z = disabledFit("normal_stress_z");
  ProfileFitSettings profile;         // used for the incline family only
  PhysicalConstants constants;
  LeastSquaresOptions solver;
  int curve_samples = 200;
};

struct CurvePoint {
  double x = 0.0;
  double y = 0.0;
  double control = 0.0;  // the case's D_o or angle (profiles), else 0
};

struct FitOutcome {
  std::string name;
  std::string formula;
  std::string x_quantity, y_quantity;
  PointFilter filter;
  std::string filter_description;
  FilterReport filter_report;
  std::vector<DataPoint> points_used;      // group = index into the family's cases
  std::vector<double> points_control;      // the case control value of each used point
  std::vector<std::string> fixed_parameter_names;
  std::vector<double> fixed_parameter_values;
  std::vector<std::string> fixed_parameter_sources;  // where each fixed value came from
  std::vector<std::string> cases_missing;  // requested profile angles without data
  FitResult result;                        // result.status: ok, ok_no_covariance or failed
  std::optional<GoodnessOfFit> goodness;   // of a fit that did not fail and has dof >= 1
  std::vector<double> residuals_z;         // (y - f)/se per used point, in points_used order
  // Delete-one-case jackknife SE per parameter (fit/error_models.hpp), NaN with < 3 cases.
  // The reported SE is the larger of it and result.standard_errors (reportedError):
  // bench/weighting-study shows that only this keeps ~68 % coverage with case offsets.
  std::vector<double> case_jackknife_se;
  double reportedError(std::size_t k) const;
  std::vector<CurvePoint> curve;           // empty when the fit failed
  // A choice between a form and its limit (the normal-stress ratios): the fit used in this
  // one's place, the one this fit stands in for, and why (all empty where no choice is made).
  std::string replaced_by, replaces, choice;
  bool failed() const { return result.status == FitStatus::kFailed; }
};

struct RangeSummary {
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
  std::size_t n_points = 0;
};

struct DerivedPredictions {
  // mu = I^(2-n)/m (Eq. mu_I_2) with (m, n) of the eta_hat fit, and with n of the joint
  // profile fit (the paper's n = 1.905); empty when the fits are missing.
  bool has_mu_from_eta_hat = false;
  double m = 0.0, n = 0.0;
  std::vector<CurvePoint> mu_from_eta_hat;
  bool has_mu_from_profile = false;
  double n_profile = 0.0;
  std::vector<CurvePoint> mu_from_profile;
  RangeSummary reynolds_shear_fitted;  // Re_G = 1/eta_hat over the eta_hat fit points
  RangeSummary reynolds_shear_roi;     // Re_G over every ROI point with a finite value
  // Re = rho |v| L / eta over the ROI points with eta > 0; L = D_o (bin) or H (incline).
  RangeSummary reynolds;
  std::size_t reynolds_above_one = 0;
  std::string reynolds_length;
};

struct CorrelationSet {
  FlowFamily family = FlowFamily::kBin;
  std::vector<FitOutcome> fits;
  DerivedPredictions derived;
};

// Parameter names of a correlation's model, in the order of initial_guess and bounds:
// "jop" (mu_s, mu_m, I0), "eta_bar" (a, b), "u_bar" (g, h), "eta_hat" (m, n), "phi"
// (phi_m, r, s), "normal_stress" (k_0, k_inf, I_k). Throws std::invalid_argument for any other name.
std::vector<std::string> correlationParameterNames(const std::string& correlation);

// Fits every enabled correlation. A fit that cannot be done is recorded as failed (see
// above) and the others go on; throws std::invalid_argument for unusable settings and
// std::runtime_error for unusable case data (a profile case without H > 0 or phi).
CorrelationSet fitCorrelations(FlowFamily family, const std::vector<CaseData>& cases,
                               const CorrelationSettings& settings);

// The velocity-profile fits alone (per angle and joint), m > 0 given, m_source saying
// where it came from. When none of the requested angles has a case, one failed outcome
// ("profile_joint", or "profile_per_angle" when joint is off) says so.
std::vector<FitOutcome> fitVelocityProfiles(const std::vector<CaseData>& cases, double m,
                                            const CorrelationSettings& settings,
                                            const std::string& m_source = "given");

}  // namespace fit
