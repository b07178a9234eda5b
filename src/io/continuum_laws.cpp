#include "io/continuum_laws.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/fit_points.hpp"
#include "io/h5_file.hpp"
#include "io/settings_reader.hpp"
#include "io/stage_inputs.hpp"

namespace io {

using nlohmann::json;

namespace {

continuum::BaseFriction baseFriction(const std::string& base, const std::string& where) {
  if (base == "no_slip") return continuum::BaseFriction::kNoSlip;
  if (base == "free_slip") return continuum::BaseFriction::kFreeSlip;
  if (base == "coulomb") return continuum::BaseFriction::kCoulomb;
  throw std::runtime_error("settings " + where + " = '" + base + "' must be no_slip, free_slip or coulomb");
}

std::vector<double> numbers(const json& j, const std::string& key, const std::string& where) {
  if (!j.contains(key)) return {};
  if (!j.at(key).is_array()) throw std::runtime_error("settings " + where + "." + key + " must be an array of numbers");
  std::vector<double> out;
  for (const json& x : j.at(key)) {
    if (!x.is_number()) throw std::runtime_error("settings " + where + "." + key + " = " + j.at(key).dump() + " must hold numbers");
    out.push_back(x.get<double>());
  }
  return out;
}

// Parameters of a fit that did not fail, or null.
const json* usableParams(const json& fits, const std::string& name) {
  if (!fits.contains(name)) return nullptr;
  const json& f = fits.at(name);
  if (f.value("status", "") == "failed" || !f.contains("params") || !f.at("params").is_object()) return nullptr;
  return &f.at("params");
}

double paramValue(const json& params, const std::string& name, const std::string& where) {
  if (!params.contains(name) || !params.at(name).contains("value") || !params.at(name).at("value").is_number()) {
    throw std::runtime_error(where + ": parameter " + name + " has no numeric value");
  }
  return params.at(name).at("value").get<double>();
}

continuum::SolidFractionBranch fittedBranch(const json& params, const std::string& where) {
  return {paramValue(params, "phi_m", where), paramValue(params, "r", where), paramValue(params, "s", where)};
}

}  // namespace

namespace {

// The least and largest x of a fit's points file (x y se case), NaN without one.
std::pair<double, double> fittedXRange(const json& fit) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const std::string path = fit.value("points_file", "");
  if (path.empty()) return {kNaN, kNaN};
  double least = kNaN, largest = kNaN;
  for (const FitPoint& p : readFitPoints(path)) {
    least = std::isnan(least) ? p.x : std::min(least, p.x);
    largest = std::isnan(largest) ? p.x : std::max(largest, p.x);
  }
  return {least, largest};
}
double largestFittedX(const json& fit) { return fittedXRange(fit).second; }

// The covariance of the fit's parameters `names` scaled to their reported se
// (C_ij se_i se_j / sqrt(C_ii C_jj)), appended to `out` as `as`; a parameter without a
// finite se (held on a bound) is left out: it is held.
void appendCovariance(const json& fit, const std::vector<std::string>& names,
                      const std::vector<continuum::LawParameter>& as, continuum::LawCovariance* out) {
  if (!fit.contains("covariance") || !fit.at("covariance").is_array()) return;
  const json& c = fit.at("covariance");
  const std::vector<std::string> order = fit.at("parameter_names").get<std::vector<std::string>>();
  std::vector<std::size_t> index;  // into `order`
  std::vector<double> scale;
  std::vector<continuum::LawParameter> kept;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(std::find(order.begin(), order.end(), names[k]) - order.begin());
    const json& se = fit.at("params").at(names[k]).at("se");
    if (i == order.size() || !se.is_number()) continue;
    const double variance = c.at(i).at(i).get<double>();
    if (!(variance > 0.0)) continue;
    index.push_back(i);
    scale.push_back(se.get<double>() / std::sqrt(variance));
    kept.push_back(as[k]);
  }
  const std::size_t n0 = out->parameters.size(), n = kept.size();
  Eigen::MatrixXd grown = Eigen::MatrixXd::Zero(n0 + n, n0 + n);
  grown.topLeftCorner(n0, n0) = out->covariance;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b)
      grown(n0 + a, n0 + b) = c.at(index[a]).at(index[b]).get<double>() * scale[a] * scale[b];
  out->covariance = grown;
  out->parameters.insert(out->parameters.end(), kept.begin(), kept.end());
}

// The bin's law with phi(I) to the outlet's I: the fits' phi_to_outlet as the branch above
// the split, held only beyond the largest I it saw.
void addDilatingOutlet(const json& fits, const std::string& path, const SystemLaw& bin, SystemLaw* out) {
  out->layer_heights = bin.layer_heights;
  out->fitted_I_max = bin.fitted_I_max;
  out->sources = {{"eta_hat", path}, {"phi", path}, {"phi_to_outlet", "none"}};
  const json* to_outlet = usableParams(fits, "phi_to_outlet");
  if (!to_outlet) {
    out->why = "undetermined: " + path + " has no usable phi_to_outlet fit";
    return;
  }
  continuum::ContinuumLaw law = *bin.law;
  law.solid_fraction.high = fittedBranch(*to_outlet, path + " phi_to_outlet");
  law.solid_fraction.held_above = largestFittedX(fits.at("phi_to_outlet"));
  try {
    continuum::validate(law);
  } catch (const std::exception& e) {
    out->why = std::string("undetermined: phi_to_outlet of ") + path + " is not admissible (" + e.what() + ")";
    return;
  }
  out->law = law;
  out->why.clear();
  out->sources["phi_to_outlet"] = path;
}

}  // namespace

// One family's fits (its "family" says bin or incline) -> that system's law, when its
// eta_hat and phi fits exist and the law they make is admissible (continuum::validate).
void applyFits(const std::string& path, const json& settings, Laws* laws) {
  const json j = json::parse(readText(path));
  const std::string family = j.value("family", "");
  if (family != "bin" && family != "incline") {
    throw std::runtime_error("fits " + path + ": family = '" + family + "' must be bin or incline");
  }
  const json& fits = j.at("fits");
  SystemLaw& target = family == "bin" ? laws->bin : laws->incline;
  for (const json& input : j.value("inputs", json::array()))
    if (input.contains("control") && input.contains("layer_height") && input.at("layer_height").is_number())
      target.layer_heights[input.at("control").get<double>()] = input.at("layer_height").get<double>();
  const json& c = settings.at("constants");
  continuum::ContinuumLaw law;
  law.constants = {settings::requiredNumber(c, "density", "constants"),
                   settings::requiredNumber(c, "diameter", "constants"),
                   settings::requiredNumber(c, "gravity", "constants")};
  const json* eta = usableParams(fits, "eta_hat");
  const std::string phi_high_name = family == "incline" ? "phi" : "phi_high_I";
  const json* phi = family == "incline" ? usableParams(fits, "phi") : usableParams(fits, "phi_low_I");
  const json* phi_high = usableParams(fits, phi_high_name);
  // the law's pressure P = tr(sigma)/3: the incline needs P_y'/P, the bin P_z/P (doc/DESIGN.md Sec. 10)
  // the saturating form, or its constant limit where the fit stage chose that (fit/correlations.hpp)
  const std::string ratio_name = fitInUse(fits, family == "incline" ? "normal_stress_y" : "normal_stress_z");
  const bool ratio_constant = fits.contains(ratio_name) && fits.at(ratio_name).value("replaces", json(nullptr)).is_string();
  const json* ratio = usableParams(fits, ratio_name);
  if (!eta || !phi || !phi_high || !ratio) {
    target.why = "undetermined: " + path + " has no usable " +
                 (!eta                  ? std::string("eta_hat")
                  : !ratio              ? ratio_name
                  : family == "incline" ? std::string("phi")
                                        : std::string("phi_low_I/phi_high_I")) +
                 " fit";
    target.sources = {{"eta_hat", eta ? path : "none"}, {"phi", phi && phi_high ? path : "none"},
                      {ratio_name, ratio ? path : "none"}};
    std::cerr << "continuum: warning: the " << family << " is not solved: " << target.why << "\n";
    return;
  }
  law.viscosity = {paramValue(*eta, "m", path + " eta_hat"), paramValue(*eta, "n", path + " eta_hat")};
  law.solid_fraction.low = fittedBranch(*phi, path + " phi");
  law.solid_fraction.high = fittedBranch(*phi_high, path + " phi");
  if (family == "bin") law.solid_fraction.split = settings::requiredNumber(settings.at("bin"), "phi_split_I", "bin");
  law.solid_fraction.held_above = largestFittedX(fits.at(phi_high_name));  // phi is not extrapolated
  if (!std::isfinite(law.solid_fraction.held_above)) law.solid_fraction.held_above = std::numeric_limits<double>::infinity();
  auto ratioParam = [&](const char* name) { return paramValue(*ratio, name, path + " " + ratio_name); };
  // a constant k is the form with k_0 = k_inf = k (I_k then plays no part)
  continuum::StressRatioLaw k = ratio_constant ? continuum::StressRatioLaw{ratioParam("k"), ratioParam("k"), 1.0}
                                               : continuum::StressRatioLaw{ratioParam("k_0"), ratioParam("k_inf"),
                                                                           ratioParam("I_k")};
  const auto [ratio_lo, ratio_hi] = fittedXRange(fits.at(ratio_name));  // held outside the data's I
  if (std::isfinite(ratio_lo)) k.held_below = ratio_lo;
  if (std::isfinite(ratio_hi)) k.held_above = ratio_hi;
  (family == "incline" ? law.normal_stress_y : law.normal_stress_z) = k;
  // the alternative: the same phi(I) with the family's own Jop mu(I) fit (doc/DESIGN.md Sec. 10)
  SystemLaw& alternative = family == "bin" ? laws->bin_jop : laws->incline_jop;
  alternative.layer_heights = target.layer_heights;
  if (const json* jop = usableParams(fits, "jop")) {
    continuum::ContinuumLaw jop_law = law;
    jop_law.model = continuum::ViscosityModel::kJop;
    jop_law.jop = {paramValue(*jop, "mu_s", path + " jop"), paramValue(*jop, "mu_m", path + " jop"),
                   paramValue(*jop, "I0", path + " jop")};
    try {
      continuum::validate(jop_law);
      alternative.law = jop_law;
      alternative.why.clear();
    } catch (const std::exception& e) {
      alternative.why = std::string("undetermined: the Jop law of ") + path + " is not admissible (" + e.what() + ")";
    }
  } else {
    alternative.why = "undetermined: " + path + " has no usable jop fit";
  }
  alternative.sources = {{"jop", alternative.law ? path : "none"}, {"phi", path}, {ratio_name, path}};
  try {
    continuum::validate(law);
  } catch (const std::exception& e) {
    target.why = std::string("undetermined: the law of ") + path + " is not admissible (" + e.what() + ")";
    target.sources = {{"eta_hat", path}, {"phi", path}, {ratio_name, path}};
    std::cerr << "continuum: warning: the " << family << " is not solved: " << target.why << "\n";
    return;
  }
  target.law = law;
  target.why.clear();
  using P = continuum::LawParameter;
  target.covariance = {};
  appendCovariance(fits.at("eta_hat"), {"m", "n"}, {P::kM, P::kN}, &target.covariance);
  const std::vector<P> ratio_parameters = family == "incline"
                                              ? std::vector<P>{P::kRatioYK0, P::kRatioYKInf, P::kRatioYIk}
                                              : std::vector<P>{P::kRatioZK0, P::kRatioZKInf, P::kRatioZIk};
  if (ratio_constant)  // k moves k_0 and k_inf together: one variance in all four cells
    appendCovariance(fits.at(ratio_name), {"k", "k"}, {ratio_parameters[0], ratio_parameters[1]}, &target.covariance);
  else
    appendCovariance(fits.at(ratio_name), {"k_0", "k_inf", "I_k"}, ratio_parameters, &target.covariance);
  target.fitted_I_max = largestFittedX(fits.at("eta_hat"));
  target.sources = {{"eta_hat", path}, {"phi", path}, {ratio_name, path}};
  if (family == "bin") addDilatingOutlet(fits, path, target, &laws->bin_dilating);
}

double addMeasuredFill(const std::string& bin_fields, Laws* laws) {
  const std::string path = resolveH5(bin_fields);
  const H5Reader in(path);
  if (in.readString("system") != "bin") throw std::runtime_error(path + ": not a bin's fields");
  const double outlet = json::parse(in.readString("config")).at("bin").at("outlet_width").get<double>();
  const double height = in.readScalar("flow/free_surface_mean") - in.readScalar("base_height");
  for (SystemLaw* s : {&laws->bin, &laws->bin_jop, &laws->bin_dilating}) s->layer_heights.emplace(outlet, height);
  return outlet;
}

double measuredHeight(const SystemLaw& s, double control, double fallback, std::string* source) {
  for (const auto& [c, h] : s.layer_heights) {
    if (std::abs(c - control) < 1e-9) {
      *source = "DEM (fits inputs)";
      return h;
    }
  }
  *source = "settings";
  return fallback;
}

nlohmann::json binAtMeasuredFill(const SystemLaw& bin, const nlohmann::json& b, double outlet, std::string* source) {
  nlohmann::json b_case = b;
  b_case["fill_height"] = measuredHeight(bin, outlet, settings::requiredNumber(b, "fill_height", "bin"), source);
  return b_case;
}

namespace {
json ratioToJson(const continuum::StressRatioLaw& k) {
  return {{"k_0", k.k_0}, {"k_inf", k.k_inf}, {"I_k", k.I_k}, {"held_below_I", k.held_below},
          {"held_above_I", std::isfinite(k.held_above) ? json(k.held_above) : json(nullptr)}};
}
}  // namespace

nlohmann::json lawToJson(const SystemLaw& s) {
  if (!s.law) return json{{"solved", false}, {"why", s.why}, {"sources", s.sources}};
  const continuum::ContinuumLaw& l = *s.law;
  return json{{"solved", true},
              {"m", l.viscosity.m},
              {"n", l.viscosity.n},
              {"phi_low", {l.solid_fraction.low.phi_m, l.solid_fraction.low.r, l.solid_fraction.low.s}},
              {"phi_high", {l.solid_fraction.high.phi_m, l.solid_fraction.high.r, l.solid_fraction.high.s}},
              {"phi_split_I", l.solid_fraction.split},
              {"phi_held_above_I", std::isfinite(l.solid_fraction.held_above) ? json(l.solid_fraction.held_above) : json(nullptr)},
              {"normal_stress_y", ratioToJson(l.normal_stress_y)},
              {"normal_stress_z", ratioToJson(l.normal_stress_z)},
              {"sources", s.sources}};
}

continuum::BinFlowSettings binSettings(const json& b, double outlet) {
  continuum::BinFlowSettings s;
  s.geometry = {settings::requiredNumber(b, "width", "bin"), settings::requiredNumber(b, "fill_height", "bin"), outlet,
                settings::requiredNumber(b, "thickness", "bin")};
  s.grid_spacing = settings::requiredNumber(b, "grid_spacing", "bin");
  s.base = baseFriction(b.value("base", ""), "bin.base");
  s.wall_friction = settings::optionalNumber(b, "wall_friction", s.wall_friction, "bin");
  s.slip_velocity_floor = settings::optionalNumber(b, "slip_velocity_floor", s.slip_velocity_floor, "bin");
  s.regularisation_shear_rate = settings::requiredNumber(b, "regularisation_shear_rate", "bin");
  s.pressure_floor = settings::requiredNumber(b, "pressure_floor", "bin");
  s.initial_shear_rate = settings::requiredNumber(b, "initial_shear_rate", "bin");
  if (!b.contains("inertia") || !b.at("inertia").is_boolean()) {
    throw std::runtime_error("settings bin.inertia must be true or false");
  }
  s.inertia = b.at("inertia").get<bool>();
  s.max_iterations = static_cast<int>(settings::requiredNumber(b, "max_iterations", "bin"));
  s.tolerance = settings::requiredNumber(b, "tolerance", "bin");
  s.relaxation = settings::requiredNumber(b, "relaxation", "bin");
  return s;
}

std::vector<continuum::SensitivityVariant> sensitivityVariants(const json& checks, const json& bin) {
  settings::requireKnownKeys(checks, "checks",
                             {"outlet", "grid_spacings", "regularisation_factors", "pressure_floor_factors", "bases"});
  const double outlet = settings::requiredNumber(checks, "outlet", "checks");
  std::vector<continuum::BaseFriction> bases;
  if (checks.contains("bases")) {
    for (const json& b : checks.at("bases")) {
      if (!b.is_string()) throw std::runtime_error("settings checks.bases must hold strings");
      bases.push_back(baseFriction(b.get<std::string>(), "checks.bases"));
    }
  }
  return continuum::sensitivityVariants(binSettings(bin, outlet), numbers(checks, "grid_spacings", "checks"),
                                        numbers(checks, "regularisation_factors", "checks"),
                                        numbers(checks, "pressure_floor_factors", "checks"), bases);
}

}  // namespace io
