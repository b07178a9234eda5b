// The model and protocol paragraph of the report, as macros (STYLE: every number of the
// report comes from a generated macro file). Each case's resolved config (the run
// manifests' "config", recorded again on the fields/rheology root) is read by the stage
// into a CaseParameters; the cases of one flow family become one set of macros
// <prefix><Quantity>. A quantity equal in every case is one value ("0.9"); one that
// differs, or the case control (outlet width, angle), is the list of its distinct
// values in case order ("6, 7, 8"). Values are LaTeX for math mode: 1e6 -> 10^{6},
// 1.5e-4 -> 1.5\times10^{-4}; counts are integers with thin-space thousands (150\,000).
#pragma once
#include <limits>
#include <string>
#include <vector>

namespace plot {

// One case's resolved config, in the code's units (d = rho = g = 1). A quantity the
// system does not have (the bin's angle, the incline's outlet) stays NaN.
struct CaseParameters {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  // particles
  double particle_count = kNone, diameter_min = kNone, diameter_max = kNone, density = kNone;
  // contact law: k_n, e_p, mu_p and how gamma_n is set
  double stiffness = kNone, restitution = kNone, friction = kNone;
  std::string damping_model;
  // run protocol: Delta t, number of steps, sampling from t_0 every n_s steps
  double dt = kNone, steps = kNone, sample_start_time = kNone, sample_interval_steps = kNone;
  double coarse_grain_width = kNone;  // w of the Heaviside boxes
  // steadiness criterion (cg/steadiness.hpp): trailing window, limit on the drift rate, k;
  // the remaining approach's limit and k (0: not judged), the extrapolation's windows
  double steady_window = kNone, max_drift_rate = kNone, steady_significance = kNone;
  double max_remaining = kNone, remaining_significance = kNone, extrapolate_at = kNone;
  // bin: W (x), L (z), D_o, re-insertion band above the free surface
  double bin_width = kNone, bin_thickness = kNone, outlet_width = kNone;
  double reinsert_min_height = kNone, reinsert_max_height = kNone;
  // incline: length (x), width (z), theta in degrees, bumpy base thickness
  double incline_length = kNone, incline_width = kNone, angle_deg = kNone, base_thickness = kNone;
};

struct Macro {
  std::string name, value;
};

// 2500 -> "2500", 150000 -> "150\,000", 1e6 -> "10^{6}", 1e-4 -> "10^{-4}",
// 1.5e-4 -> "1.5\times10^{-4}", 0.9 -> "0.9", NaN -> "n/a".
std::string latexNumber(double x);
// A count: rounded to an integer, thousands separated by \, ("150\,000").
std::string latexCount(double x);

// The distinct values of one quantity over the cases, in case order, NaN skipped.
std::vector<double> distinctValues(const std::vector<double>& values);

// Particles, contact law, time step and coarse-graining width of the cases:
// <prefix>ParticleCount, DiameterMin, DiameterMax, Density, Stiffness, Restitution,
// Friction, DampingModel, TimeStep, CgWidth.
std::vector<Macro> materialMacros(const std::string& prefix, const std::vector<CaseParameters>& cases);

// materialMacros plus the protocol and the geometry of one flow family: Steps, TotalTime
// (steps dt), SampleStartTime, SampleIntervalSteps, SampleInterval (n_s dt), SampleWindow
// (steps dt - SampleStartTime), SteadyWindow, MaxDriftRate, SteadySignificance, RunsPerCase,
// NumCases; bin: Width, Thickness, OutletWidths,
// ReinsertMinHeight, ReinsertMaxHeight; incline: Length, Width, Angles, BaseThickness.
// A quantity that is NaN in every case is left out (the report shows n/a for it).
std::vector<Macro> familyMacros(const std::string& prefix, const std::vector<CaseParameters>& cases, double runs_per_case);

}  // namespace plot
