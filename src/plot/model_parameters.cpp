#include "plot/model_parameters.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

namespace plot {

namespace {

// Shortest decimal that round-trips to 6 significant digits: 0.9, 1.25, 7.
std::string decimal(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

std::string latexList(const std::vector<double>& values, const std::function<std::string(double)>& format) {
  if (values.empty()) return "n/a";
  std::string text;
  for (double v : values) text += (text.empty() ? "" : ", ") + format(v);
  return text;
}

std::string latexWord(const std::string& word) {
  std::string out;
  for (char ch : word) {
    if (ch == '_' || ch == '%' || ch == '&' || ch == '#') out += '\\';
    out += ch;
  }
  return out.empty() ? "n/a" : out;
}

}  // namespace

std::string latexNumber(double x) {
  if (!std::isfinite(x)) return "n/a";
  if (x == 0.0) return "0";
  const double magnitude = std::fabs(x);
  const int exponent = static_cast<int>(std::floor(std::log10(magnitude) + 1e-12));
  const bool plain = magnitude >= 1e-3 && magnitude < 1e5;
  if (plain) return decimal(x);
  const double mantissa = x / std::pow(10.0, exponent);
  const std::string power = "10^{" + std::to_string(exponent) + "}";
  if (std::fabs(mantissa - 1.0) < 1e-9) return power;
  if (std::fabs(mantissa + 1.0) < 1e-9) return "-" + power;
  return decimal(mantissa) + "\\times" + power;
}

std::string latexCount(double x) {
  if (!std::isfinite(x)) return "n/a";
  const long long n = std::llround(x);
  std::string digits = std::to_string(n < 0 ? -n : n);
  std::string out;
  // Thousands separated by a thin space only from five digits up (2500, but 150\,000).
  for (std::size_t k = 0; k < digits.size(); ++k) {
    if (digits.size() > 4 && k > 0 && (digits.size() - k) % 3 == 0) out += "\\,";
    out += digits[k];
  }
  return (n < 0 ? "-" : "") + out;
}

std::vector<double> distinctValues(const std::vector<double>& values) {
  std::vector<double> out;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    bool seen = false;
    for (double u : out) seen = seen || u == v;
    if (!seen) out.push_back(v);
  }
  return out;
}

namespace {

using Field = std::function<double(const CaseParameters&)>;

std::vector<double> over(const std::vector<CaseParameters>& cases, const Field& f) {
  std::vector<double> values;
  for (const CaseParameters& c : cases) values.push_back(f(c));
  return distinctValues(values);
}

// name -> the distinct values over the cases, formatted; left out when every case lacks it.
void add(std::vector<Macro>& out, const std::string& name, const std::vector<CaseParameters>& cases, const Field& f,
         const std::function<std::string(double)>& format = latexNumber) {
  const std::vector<double> values = over(cases, f);
  if (!values.empty()) out.push_back({name, latexList(values, format)});
}

}  // namespace

std::vector<Macro> materialMacros(const std::string& prefix, const std::vector<CaseParameters>& cases) {
  std::vector<Macro> out;
  add(out, prefix + "ParticleCount", cases, [](const CaseParameters& c) { return c.particle_count; }, latexCount);
  add(out, prefix + "DiameterMin", cases, [](const CaseParameters& c) { return c.diameter_min; });
  add(out, prefix + "DiameterMax", cases, [](const CaseParameters& c) { return c.diameter_max; });
  add(out, prefix + "Density", cases, [](const CaseParameters& c) { return c.density; });
  add(out, prefix + "Stiffness", cases, [](const CaseParameters& c) { return c.stiffness; });
  add(out, prefix + "Restitution", cases, [](const CaseParameters& c) { return c.restitution; });
  add(out, prefix + "Friction", cases, [](const CaseParameters& c) { return c.friction; });
  std::vector<std::string> models;
  for (const CaseParameters& c : cases) {
    bool seen = c.damping_model.empty();
    for (const std::string& m : models) seen = seen || m == c.damping_model;
    if (!seen) models.push_back(c.damping_model);
  }
  if (!models.empty()) {
    std::string text;
    for (const std::string& m : models) text += (text.empty() ? "" : ", ") + latexWord(m);
    out.push_back({prefix + "DampingModel", text});
  }
  add(out, prefix + "TimeStep", cases, [](const CaseParameters& c) { return c.dt; });
  add(out, prefix + "CgWidth", cases, [](const CaseParameters& c) { return c.coarse_grain_width; });
  return out;
}

std::vector<Macro> familyMacros(const std::string& prefix, const std::vector<CaseParameters>& cases, double runs_per_case) {
  std::vector<Macro> out = materialMacros(prefix, cases);
  add(out, prefix + "Steps", cases, [](const CaseParameters& c) { return c.steps; }, latexCount);
  add(out, prefix + "TotalTime", cases, [](const CaseParameters& c) { return c.steps * c.dt; });
  add(out, prefix + "SampleStartTime", cases, [](const CaseParameters& c) { return c.sample_start_time; });
  add(out, prefix + "SampleIntervalSteps", cases, [](const CaseParameters& c) { return c.sample_interval_steps; },
      latexCount);
  add(out, prefix + "SampleInterval", cases, [](const CaseParameters& c) { return c.sample_interval_steps * c.dt; });
  add(out, prefix + "SampleWindow", cases, [](const CaseParameters& c) { return c.steps * c.dt - c.sample_start_time; });
  add(out, prefix + "SteadyWindow", cases, [](const CaseParameters& c) { return c.steady_window; });
  add(out, prefix + "MaxDriftRate", cases, [](const CaseParameters& c) { return c.max_drift_rate; });
  add(out, prefix + "SteadySignificance", cases, [](const CaseParameters& c) { return c.steady_significance; });
  add(out, prefix + "SteadyMaxRemaining", cases, [](const CaseParameters& c) { return c.max_remaining; });
  add(out, prefix + "SteadyRemainingSignificance", cases,
      [](const CaseParameters& c) { return c.remaining_significance; });
  add(out, prefix + "SteadyExtrapolateAt", cases, [](const CaseParameters& c) { return c.extrapolate_at; });
  out.push_back({prefix + "RunsPerCase", latexCount(runs_per_case)});
  out.push_back({prefix + "NumCases", latexCount(static_cast<double>(cases.size()))});
  add(out, prefix + "Width", cases, [](const CaseParameters& c) { return c.bin_width; });
  add(out, prefix + "Thickness", cases, [](const CaseParameters& c) { return c.bin_thickness; });
  add(out, prefix + "OutletWidths", cases, [](const CaseParameters& c) { return c.outlet_width; });
  add(out, prefix + "ReinsertMinHeight", cases, [](const CaseParameters& c) { return c.reinsert_min_height; });
  add(out, prefix + "ReinsertMaxHeight", cases, [](const CaseParameters& c) { return c.reinsert_max_height; });
  add(out, prefix + "Length", cases, [](const CaseParameters& c) { return c.incline_length; });
  add(out, prefix + "Width", cases, [](const CaseParameters& c) { return c.incline_width; });
  add(out, prefix + "Angles", cases, [](const CaseParameters& c) { return c.angle_deg; });
  add(out, prefix + "BaseThickness", cases, [](const CaseParameters& c) { return c.base_thickness; });
  return out;
}

}  // namespace plot
