// fit: rheology manifests of one flow family -> FITS.json + FITS.manifest.json and
// gnuplot-ready text files (DESIGN Sec. 1 and 6). Parses data/fit.json into
// fit::CorrelationSettings, reads each rheology.h5 into fit::CaseData, calls
// fit::fitCorrelations, writes the results.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fit/correlations.hpp"
#include "io/atomic_file.hpp"
#include "io/cli.hpp"
#include "io/h5_file.hpp"
#include "io/manifest.hpp"

namespace {

using nlohmann::json;
constexpr double kInf = std::numeric_limits<double>::infinity();

const char* kUsage =
    "fit --settings data/fit.json --family bin|incline RHEOLOGY.manifest.json... --out FITS.json\n"
    "    [--strict] [--include-unsteady]\n"
    "\n"
    "Fits the paper's correlations (DESIGN Sec. 6) with Ceres to the region-of-interest points\n"
    "of every case given (bin: all outlets pooled; incline: all angles pooled): Jop mu(I),\n"
    "1/eta_bar = a I^b, u_bar^2 = g I^h, 1/eta_hat = m I^n, phi = phi_m - r I^s (per I range),\n"
    "and for the incline the velocity profile v_x(y) with m fixed and n fitted, per angle and\n"
    "jointly. Ranges, standard-error filters, initial guesses and bounds come from --settings.\n"
    "\n"
    "Each manifest is verified (sha256) and its rheology .h5 output is read (mean/Q, stderr/Q,\n"
    "roi, grid/x, grid/y, free_surface, base_height, attribute config).\n"
    "\n"
    "Writes FITS.json (per fit: model, params with se, covariance, points used and excluded\n"
    "by reason, range, filter, chi2, dof, solver summary; derived predictions), the manifest\n"
    "FITS.manifest.json, and beside them <stem>_<fit>_points.dat (x y se case) and\n"
    "<stem>_<fit>_curve.dat (x y case), case = D_o (bin) or angle (incline).\n"
    "\n"
    "A fit that cannot be done (too few points after its filter, no usable Ceres solution,\n"
    "a singular covariance without convergence) does not stop the others: it is recorded\n"
    "with status \"failed\" and its reason, its points file holds the filtered points\n"
    "(possibly none) and its curve file only the header; a warning goes to stderr. A fit\n"
    "that converged with a singular covariance has status \"ok_no_covariance\" and\n"
    "se null. A fit that converged with a parameter on one of its bounds has status\n"
    "\"ok_at_bound\": that parameter (at_bound \"lower\" or \"upper\", se null) is held\n"
    "there, out of the dof, and the others' se are conditional on it. The others \"ok\".\n"
    "The incline profile fits take m from the incline's own eta_hat fit; when that fit failed\n"
    "or gave m <= 0 or n >= 2 they are undetermined (status failed, \"undetermined: why\").\n"
    "A rheology manifest labelled not steady (extra.steady = false) is left out of every fit\n"
    "unless --include-unsteady is given, and listed under excluded_unsteady.\n"
    "Exit status 1: bad settings, bad or missing inputs, I/O errors, or (with --strict)\n"
    "any failed fit.\n"
    "\n"
    "Options:\n"
    "  --settings PATH   fit settings JSON (data/fit.json)\n"
    "  --family NAME     bin or incline (the block of the settings used)\n"
    "  --out PATH        output FITS.json (its stem names the other files)\n"
    "  --strict          exit 1 when any fit failed (the outputs are still written)\n"
    "  --include-unsteady  fit cases labelled not steady as well\n"
    "  --help            this text\n";

// ---- settings: JSON -> fit::CorrelationSettings ------------------------------------

bool isDoc(const std::string& key) { return key.rfind("_doc", 0) == 0; }

void requireKnownKeys(const json& j, const std::string& where, const std::vector<std::string>& known) {
  if (!j.is_object()) throw std::runtime_error("settings " + where + " must be an object");
  for (const auto& [key, value] : j.items()) {
    if (isDoc(key)) continue;
    bool found = false;
    for (const std::string& k : known) found = found || k == key;
    if (!found) throw std::runtime_error("settings " + where + ": unknown key '" + key + "'");
  }
}

double number(const json& j, const std::string& key, double fallback, const std::string& where) {
  if (!j.contains(key) || j.at(key).is_null()) return fallback;
  if (!j.at(key).is_number()) {
    throw std::runtime_error("settings " + where + "." + key + " = " + j.at(key).dump() +
                             " must be a number");
  }
  return j.at(key).get<double>();
}

bool flag(const json& j, const std::string& key, bool fallback, const std::string& where) {
  if (!j.contains(key)) return fallback;
  if (!j.at(key).is_boolean()) {
    throw std::runtime_error("settings " + where + "." + key + " = " + j.at(key).dump() +
                             " must be true or false");
  }
  return j.at(key).get<bool>();
}

fit::ParameterBound parseBound(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) {
    throw std::runtime_error("settings " + where + " = " + j.dump() + " must be [lower, upper]");
  }
  return {j[0].get<double>(), j[1].get<double>()};
}

fit::ModelFitSettings parseModelFit(const json& j, const std::string& correlation,
                                    const std::string& name, const std::string& where) {
  requireKnownKeys(j, where, {"name", "enabled", "I_greater_than", "I_at_most", "max_relative_se",
                              "initial_guess", "bounds"});
  fit::ModelFitSettings s;
  s.name = name;
  s.enabled = flag(j, "enabled", true, where);
  s.filter.x_greater_than = number(j, "I_greater_than", -kInf, where);
  s.filter.x_at_most = number(j, "I_at_most", kInf, where);
  s.filter.max_relative_se = number(j, "max_relative_se", kInf, where);
  const std::vector<std::string> names = fit::correlationParameterNames(correlation);
  const json guess = j.value("initial_guess", json::object());
  const json bounds = j.value("bounds", json::object());
  requireKnownKeys(guess, where + ".initial_guess", names);
  requireKnownKeys(bounds, where + ".bounds", names);
  for (const std::string& p : names) {
    if (!guess.contains(p)) {
      throw std::runtime_error("settings " + where + ".initial_guess lacks '" + p + "'");
    }
    s.initial_guess.push_back(number(guess, p, 0.0, where + ".initial_guess"));
    s.bounds.push_back(bounds.contains(p) ? parseBound(bounds.at(p), where + ".bounds." + p)
                                          : fit::ParameterBound{});
  }
  return s;
}

fit::ProfileFitSettings parseProfile(const json& j, const std::string& where) {
  requireKnownKeys(j, where, {"enabled", "angles_deg", "angle_tolerance_deg", "y_greater_than",
                              "y_at_most", "max_relative_se",
                              "initial_n", "n_bounds", "per_angle", "joint"});
  fit::ProfileFitSettings s;
  s.enabled = flag(j, "enabled", true, where);
  s.angles_deg = j.value("angles_deg", std::vector<double>{});
  s.angle_tolerance_deg = number(j, "angle_tolerance_deg", s.angle_tolerance_deg, where);
  s.filter.x_greater_than = number(j, "y_greater_than", -kInf, where);
  s.filter.x_at_most = number(j, "y_at_most", kInf, where);
  s.filter.max_relative_se = number(j, "max_relative_se", kInf, where);
  s.initial_n = number(j, "initial_n", s.initial_n, where);
  if (j.contains("n_bounds")) s.n_bounds = parseBound(j.at("n_bounds"), where + ".n_bounds");
  if (!(s.n_bounds.upper < 2.0)) {
    throw std::runtime_error("settings " + where + ".n_bounds upper " +
                             std::to_string(s.n_bounds.upper) + " must be < 2 (exponent 1/(2-n))");
  }
  s.per_angle = flag(j, "per_angle", s.per_angle, where);
  s.joint = flag(j, "joint", s.joint, where);
  return s;
}

fit::CorrelationSettings parseSettings(const json& root, fit::FlowFamily family) {
  requireKnownKeys(root, "(top)", {"solver", "constants", "curve_samples", "bin", "incline"});
  fit::CorrelationSettings s;
  const json solver = root.value("solver", json::object());
  requireKnownKeys(solver, "solver", {"scale_errors_by_reduced_chi2", "max_iterations"});
  s.solver.scale_errors_by_reduced_chi2 =
      flag(solver, "scale_errors_by_reduced_chi2", s.solver.scale_errors_by_reduced_chi2, "solver");
  s.solver.max_iterations = static_cast<int>(number(solver, "max_iterations", 200, "solver"));
  const json constants = root.value("constants", json::object());
  requireKnownKeys(constants, "constants", {"gravity", "diameter", "density"});
  s.constants.gravity = number(constants, "gravity", 1.0, "constants");
  s.constants.diameter = number(constants, "diameter", 1.0, "constants");
  s.constants.density = number(constants, "density", 1.0, "constants");
  s.curve_samples = static_cast<int>(number(root, "curve_samples", 200, "(top)"));

  const std::string key = fit::toString(family);
  if (!root.contains(key)) throw std::runtime_error("settings lack the block '" + key + "'");
  const json& f = root.at(key);
  requireKnownKeys(f, key, {"jop", "eta_bar", "u_bar", "eta_hat", "phi", "profile"});
  for (const char* name : {"jop", "eta_bar", "u_bar", "eta_hat", "phi"}) {
    if (!f.contains(name)) throw std::runtime_error("settings " + key + " lack '" + name + "'");
  }
  s.jop = parseModelFit(f.at("jop"), "jop", "jop", key + ".jop");
  s.eta_bar = parseModelFit(f.at("eta_bar"), "eta_bar", "eta_bar", key + ".eta_bar");
  s.u_bar = parseModelFit(f.at("u_bar"), "u_bar", "u_bar", key + ".u_bar");
  s.eta_hat = parseModelFit(f.at("eta_hat"), "eta_hat", "eta_hat", key + ".eta_hat");
  if (!f.at("phi").is_array()) throw std::runtime_error("settings " + key + ".phi must be an array");
  for (std::size_t k = 0; k < f.at("phi").size(); ++k) {
    const json& p = f.at("phi")[k];
    const std::string where = key + ".phi[" + std::to_string(k) + "]";
    if (!p.contains("name")) throw std::runtime_error("settings " + where + " lacks 'name'");
    s.phi.push_back(parseModelFit(p, "phi", p.at("name").get<std::string>(), where));
  }
  s.profile.enabled = false;
  if (f.contains("profile")) s.profile = parseProfile(f.at("profile"), key + ".profile");
  return s;
}

// ---- input: rheology.h5 -> fit::CaseData -------------------------------------------

std::string rheologyFileOf(const io::Manifest& manifest, const std::string& manifest_path) {
  for (const io::FileRecord& f : manifest.outputs) {
    if (std::filesystem::path(f.path).extension() == ".h5") return f.path;
  }
  throw std::runtime_error("manifest " + manifest_path + " lists no .h5 output");
}

fit::CaseData readCase(const std::string& h5_path, fit::FlowFamily family) {
  io::H5Reader in(h5_path);
  const json config = json::parse(in.readString("config"));
  fit::CaseData c;
  if (family == fit::FlowFamily::kBin) {
    c.control = config.at("bin").at("outlet_width").get<double>();
    c.label = "D_o=" + json(c.control).dump();
  } else {
    c.control = config.at("incline").at("angle_deg").get<double>();
    c.label = "theta=" + json(c.control).dump();
  }
  const double base = in.readScalar("base_height");
  c.layer_height = in.readScalar("free_surface") - base;

  io::Shape shape;
  const std::vector<std::int64_t> roi = in.readInts("roi", &shape);
  if (shape.size() != 2) throw std::runtime_error(h5_path + ": roi must be [ny, nx]");
  const std::size_t ny = shape[0], nx = shape[1];
  auto quantity = [&](const std::string& q) {
    io::Shape s_mean, s_se;
    std::vector<double> mean = in.readDoubles("mean/" + q, &s_mean);
    std::vector<double> se = in.readDoubles("stderr/" + q, &s_se);
    if (s_mean != shape || s_se != shape) {
      throw std::runtime_error(h5_path + ": mean/" + q + " and stderr/" + q +
                               " must have the shape of roi [ny, nx]");
    }
    return std::make_pair(mean, se);
  };
  const auto i = quantity("I"), mu = quantity("mu"), eta_bar = quantity("eta_bar"),
             u_bar2 = quantity("u_bar2"), eta_hat = quantity("eta_hat"), phi = quantity("phi"),
             speed = quantity("speed"), eta = quantity("eta"), v_x = quantity("v_x");
  auto at = [](const std::pair<std::vector<double>, std::vector<double>>& q, std::size_t k) {
    return fit::Measured{q.first[k], q.second[k]};
  };
  for (std::size_t k = 0; k < ny * nx; ++k) {
    if (roi[k] != 1) continue;
    c.points.push_back({at(i, k), at(mu, k), at(eta_bar, k), at(u_bar2, k), at(eta_hat, k),
                        at(phi, k), at(speed, k), at(eta, k)});
  }
  // v_x(y): the x-average over the grid row. The rows' errors come from the same runs,
  // so the standard error of the average is bounded by the mean of the rows' errors
  // (perfect correlation), which is what is used.
  const std::vector<double> grid_y = in.readDoubles("grid/y");
  for (std::size_t row = 0; row < ny; ++row) {
    double sum = 0.0, se_sum = 0.0;
    std::size_t n = 0;
    for (std::size_t col = 0; col < nx; ++col) {
      const fit::Measured v = at(v_x, row * nx + col);
      if (std::isfinite(v.mean) && std::isfinite(v.se)) {
        sum += v.mean;
        se_sum += v.se;
        ++n;
      }
    }
    if (n == 0) continue;
    c.profile.height.push_back(grid_y.at(row) - base);
    c.profile.velocity_x.push_back({sum / n, se_sum / n});
  }
  return c;
}

// ---- output --------------------------------------------------------------------------

json finiteOrNull(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

std::string formatTable(const std::string& header, const std::vector<std::vector<double>>& rows) {
  std::ostringstream text;
  text << std::setprecision(10) << header << "\n";
  double last_case = std::numeric_limits<double>::quiet_NaN();
  for (const std::vector<double>& row : rows) {
    if (!std::isnan(last_case) && row.back() != last_case) text << "\n\n";  // gnuplot index per case
    last_case = row.back();
    for (std::size_t k = 0; k < row.size(); ++k) text << (k ? " " : "") << row[k];
    text << "\n";
  }
  return text.str();
}

// chi2/dof against its limit, the runs test and the residuals by case (issue 21).
json goodnessToJson(const fit::FitOutcome& f) {
  if (!f.goodness) return nullptr;
  const fit::GoodnessOfFit& g = *f.goodness;
  json cases = json::array();
  for (const fit::CaseResiduals& c : g.by_case) {
    double control = std::nan("");
    for (std::size_t k = 0; k < f.points_used.size(); ++k)
      if (f.points_used[k].group == c.group) control = f.points_control[k];
    cases.push_back({{"case", finiteOrNull(control)}, {"n", c.n}, {"mean_z", c.mean_z}, {"rms_z", c.rms_z}});
  }
  return {{"verdict", g.verdict},
          {"good", g.good()},
          {"reduced_chi2", g.reduced_chi2},
          {"reduced_chi2_limit", g.reduced_chi2_limit},
          {"runs", g.runs},
          {"runs_z", g.runs_z},
          {"positive", g.positive},
          {"negative", g.negative},
          {"by_case", cases},
          {"rule", "good when chi2/dof <= 1 + 3 sqrt(2/dof) and the runs test z >= -3 (residual signs ordered by x)"}};
}

json fitToJson(const fit::FitOutcome& f) {
  const fit::FitResult& r = f.result;
  const bool has_parameters = r.status != fit::FitStatus::kFailed;
  const bool has_covariance = fit::hasCovariance(r.status);
  json params = json::object();
  if (has_parameters) {
    for (std::size_t k = 0; k < r.parameters.size(); ++k) {
      const fit::BoundState bound =
          k < r.bound_state.size() ? r.bound_state[k] : fit::BoundState::kFree;
      const double jackknife = k < f.case_jackknife_se.size() ? f.case_jackknife_se[k] : std::nan("");
      params[r.parameter_names[k]] = {
          {"value", r.parameters[k]},
          {"se", has_covariance ? finiteOrNull(f.reportedError(k)) : json(nullptr)},
          {"se_within", has_covariance ? finiteOrNull(r.standard_errors[k]) : json(nullptr)},
          {"se_case_jackknife", finiteOrNull(jackknife)},
          {"se_unscaled", has_covariance ? finiteOrNull(r.standard_errors_unscaled[k]) : json(nullptr)},
          {"at_bound", bound == fit::BoundState::kAtLower   ? json("lower")
                       : bound == fit::BoundState::kAtUpper ? json("upper")
                                                            : json(nullptr)}};
    }
  }
  json covariance = json(nullptr);
  if (has_covariance) {
    covariance = json::array();
    for (int i = 0; i < r.covariance.rows(); ++i) {
      json row = json::array();
      for (int j = 0; j < r.covariance.cols(); ++j) row.push_back(r.covariance(i, j));
      covariance.push_back(row);
    }
  }
  json fixed = json::object(), fixed_source = json::object();
  for (std::size_t k = 0; k < f.fixed_parameter_names.size(); ++k) {
    fixed[f.fixed_parameter_names[k]] = f.fixed_parameter_values[k];
    if (k < f.fixed_parameter_sources.size()) {
      fixed_source[f.fixed_parameter_names[k]] = f.fixed_parameter_sources[k];
    }
  }
  json solver = json(nullptr);
  if (r.solver_ran) {
    solver = {{"termination", r.solver.termination},
              {"usable", r.solver.usable},
              {"iterations", r.solver.iterations},
              {"initial_cost", r.solver.initial_cost},
              {"final_cost", r.solver.final_cost},
              {"message", r.solver.message}};
  }
  return {{"status", fit::toString(r.status)},
          {"reason", r.status_reason.empty() ? json(nullptr) : json(r.status_reason)},
          {"model", f.formula},
          {"x", f.x_quantity},
          {"y", f.y_quantity},
          {"parameter_names", r.parameter_names},
          {"params", has_parameters ? params : json(nullptr)},
          {"fixed_params", fixed},
          {"fixed_params_source", fixed_source},
          {"covariance", covariance},
          {"se_scaled_by_reduced_chi2", r.errors_scaled},
          {"se_rule", "se: the larger of se_within (1/se^2 weights, scaled by chi2/dof when "
                      "se_scaled_by_reduced_chi2) and se_case_jackknife (delete one case, >= 3 cases); "
                      "the covariance is the within-fit one (bench/weighting-study)"},
          {"n_used", f.filter_report.n_kept},
          {"n_input", f.filter_report.n_input},
          {"n_excluded",
           {{"invalid", f.filter_report.n_invalid},
            {"below_range", f.filter_report.n_below_range},
            {"above_range", f.filter_report.n_above_range},
            {"se_too_large", f.filter_report.n_se_too_large}}},
          {"range", {{"x_greater_than", finiteOrNull(f.filter.x_greater_than)},
                     {"x_at_most", finiteOrNull(f.filter.x_at_most)}}},
          {"filter", {{"max_relative_se", finiteOrNull(f.filter.max_relative_se)},
                      {"description", f.filter_description}}},
          {"cases_missing", f.cases_missing},
          {"chi2", has_parameters ? json(r.chi2) : json(nullptr)},
          {"dof", r.dof},
          {"reduced_chi2", has_parameters ? finiteOrNull(r.reduced_chi2) : json(nullptr)},
          {"goodness", goodnessToJson(f)},
          {"solver", solver}};
}

json rangeToJson(const fit::RangeSummary& r) {
  return {{"min", finiteOrNull(r.min)}, {"max", finiteOrNull(r.max)}, {"n_points", r.n_points}};
}

std::vector<std::vector<double>> curveRows(const std::vector<fit::CurvePoint>& curve) {
  std::vector<std::vector<double>> rows;
  for (const fit::CurvePoint& p : curve) rows.push_back({p.x, p.y, p.control});
  return rows;
}

std::string stemOf(const std::string& out) {
  const std::filesystem::path p(out);
  return (p.parent_path() / p.stem()).string();
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const auto start = std::chrono::steady_clock::now();
    io::CommandLine cli(argc, argv, kUsage, {"--settings", "--family", "--out"},
                        {"--strict", "--include-unsteady"});
    const std::string out = cli.get("--out");
    const fit::FlowFamily family = fit::parseFlowFamily(cli.get("--family"));
    const std::string settings_path = cli.get("--settings");
    if (cli.positional().empty()) cli.fail("give at least one rheology manifest");
    const json settings_json = json::parse(io::readText(settings_path));
    const fit::CorrelationSettings settings = parseSettings(settings_json, family);

    io::Manifest manifest;
    manifest.stage = "fit";
    manifest.config = {{"family", fit::toString(family)}, {"settings", settings_json}};
    manifest.inputs.push_back(io::recordFile(settings_path));
    std::vector<fit::CaseData> cases;
    json inputs = json::array(), excluded_unsteady = json::array();
    for (const std::string& manifest_path : cli.positional()) {
      const io::Manifest rheology_manifest = io::readVerifiedManifest(manifest_path);
      const std::string h5 = rheologyFileOf(rheology_manifest, manifest_path);
      manifest.inputs.push_back(io::recordFile(manifest_path));
      manifest.inputs.push_back(io::recordFile(h5));
      if (!rheology_manifest.extra.contains("steady") || !rheology_manifest.extra["steady"].is_boolean())
        throw std::runtime_error(manifest_path + " has no extra.steady label (made by an older transform?)");
      if (!rheology_manifest.extra["steady"].get<bool>() && !cli.has("--include-unsteady")) {
        excluded_unsteady.push_back(manifest_path);
        std::cerr << "warning: " << manifest_path << " is not steady: left out of the fits\n";
        continue;
      }
      cases.push_back(readCase(h5, family));
      inputs.push_back({{"manifest", manifest_path}, {"rheology", h5},
                        {"label", cases.back().label}, {"control", cases.back().control},
                        {"layer_height", cases.back().layer_height},
                        {"roi_points", cases.back().points.size()}});
    }

    const fit::CorrelationSet set = fit::fitCorrelations(family, cases, settings);

    const std::string stem = stemOf(out);
    std::vector<std::string> written;
    auto writeText = [&](const std::string& path, const std::string& text) {
      io::writeTextAtomically(path, text);
      written.push_back(path);
    };
    json fits = json::object();
    std::size_t n_failed = 0, n_no_covariance = 0;
    json status_lists = {{"ok", json::array()}, {"ok_at_bound", json::array()},
                         {"ok_no_covariance", json::array()}, {"failed", json::array()}};
    json goodness_lists = {{"good", json::array()}, {"poor", json::array()}};
    for (const fit::FitOutcome& f : set.fits) {
      status_lists[fit::toString(f.result.status)].push_back(f.name);
      if (f.failed()) {
        ++n_failed;
        std::cerr << "warning: fit '" << f.name << "' failed: " << f.result.status_reason << "\n";
      } else if (f.result.status == fit::FitStatus::kOkNoCovariance) {
        ++n_no_covariance;
        std::cerr << "warning: fit '" << f.name << "' has no standard errors: "
                  << f.result.status_reason << "\n";
      } else if (f.result.status == fit::FitStatus::kOkAtBound) {
        std::cerr << "warning: fit '" << f.name << "': " << f.result.status_reason << "\n";
      }
      if (f.goodness) {
        goodness_lists[f.goodness->good() ? "good" : "poor"].push_back(f.name);
        if (!f.goodness->good()) std::cerr << "warning: fit '" << f.name << "' is " << f.goodness->verdict << "\n";
      }
      json entry = fitToJson(f);
      std::vector<std::vector<double>> points;
      for (std::size_t k = 0; k < f.points_used.size(); ++k) {
        const fit::DataPoint& p = f.points_used[k];
        points.push_back({p.x, p.y, p.se, f.points_control[k]});
      }
      const std::string points_file = stem + "_" + f.name + "_points.dat";
      const std::string curve_file = stem + "_" + f.name + "_curve.dat";
      writeText(points_file, formatTable("# " + f.x_quantity + " " + f.y_quantity + " se case", points));
      writeText(curve_file, formatTable("# " + f.x_quantity + " " + f.y_quantity + " case  (" +
                                            f.formula + ")", curveRows(f.curve)));
      if (!f.residuals_z.empty()) {
        std::vector<std::vector<double>> residuals;
        for (std::size_t k = 0; k < f.points_used.size(); ++k)
          residuals.push_back({f.points_used[k].x, f.residuals_z[k], f.points_control[k]});
        const std::string residuals_file = stem + "_" + f.name + "_residuals.dat";
        writeText(residuals_file, formatTable("# " + f.x_quantity + " (y - f)/se case", residuals));
        entry["residuals_file"] = residuals_file;
      }
      entry["points_file"] = points_file;
      entry["curve_file"] = curve_file;
      fits[f.name] = entry;
    }
    const fit::DerivedPredictions& d = set.derived;
    json derived = {{"reynolds_shear_fitted", rangeToJson(d.reynolds_shear_fitted)},
                    {"reynolds_shear_roi", rangeToJson(d.reynolds_shear_roi)},
                    {"reynolds", rangeToJson(d.reynolds)},
                    {"reynolds_above_one", d.reynolds_above_one},
                    {"reynolds_length", d.reynolds_length}};
    if (d.has_mu_from_eta_hat) {
      const std::string file = stem + "_mu_from_eta_hat_curve.dat";
      writeText(file, formatTable("# I mu case  (mu = I^(2-n)/m, eta_hat fit)", curveRows(d.mu_from_eta_hat)));
      derived["mu_from_eta_hat"] = {{"m", d.m}, {"n", d.n}, {"curve_file", file}};
    }
    if (d.has_mu_from_profile) {
      const std::string file = stem + "_mu_from_profile_curve.dat";
      writeText(file, formatTable("# I mu case  (mu = I^(2-n)/m, n of the joint profile fit)",
                                  curveRows(d.mu_from_profile)));
      derived["mu_from_profile"] = {{"n", d.n_profile}, {"curve_file", file}};
    }
    const json result = {{"family", fit::toString(family)}, {"inputs", inputs},
                         {"excluded_unsteady", excluded_unsteady},
                         {"settings", settings_json}, {"fit_status", status_lists},
                         {"fit_goodness", goodness_lists},
                         {"fits", fits}, {"derived", derived}};
    writeText(out, result.dump(2) + "\n");

    for (const std::string& path : written) manifest.outputs.push_back(io::recordFile(path));
    manifest.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    manifest.extra = {{"fits", set.fits.size()}, {"fits_failed", n_failed},
                      {"fits_without_covariance", n_no_covariance}, {"cases", cases.size()},
                      {"excluded_unsteady", excluded_unsteady},
                      {"fits_poor", goodness_lists["poor"].size()}};
    io::writeManifest(stem + ".manifest.json", manifest);
    if (n_failed > 0 && cli.has("--strict")) {
      std::cerr << "error: " << n_failed << " of " << set.fits.size()
                << " fits failed (--strict)\n";
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
