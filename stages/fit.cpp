// fit: rheology manifests of one flow family -> FITS.json + FITS.manifest.json and
// gnuplot-ready text files (doc/DESIGN.md Sec. 1 and 6). Parses data/fit.json into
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
#include "io/fit_case.hpp"
#include "io/fit_settings_json.hpp"
#include "io/fits_json.hpp"
#include "io/manifest.hpp"
#include "io/stage_inputs.hpp"

namespace {

using nlohmann::json;

const char* kUsage =
    "fit --settings data/fit.json --family bin|incline RHEOLOGY.manifest.json... --out FITS.json\n"
    "    [--strict] [--include-unsteady]\n"
    "\n"
    "Fits the paper's correlations (doc/DESIGN.md Sec. 6) with Ceres to the region-of-interest points\n"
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
    "unless --include-unsteady is given, and listed under excluded_unsteady (or, fitted with\n"
    "--include-unsteady, under included_unsteady: every number of those fits is labelled).\n"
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

}  // namespace

int run(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  io::CommandLine cli(argc, argv, kUsage, {"--settings", "--family", "--out"},
                      {"--strict", "--include-unsteady"});
  const std::string out = cli.get("--out");
  const fit::FlowFamily family = fit::parseFlowFamily(cli.get("--family"));
  const std::string settings_path = cli.get("--settings");
  if (cli.positional().empty()) cli.fail("give at least one rheology manifest");
  const json settings_json = json::parse(io::readText(settings_path));
  const fit::CorrelationSettings settings = io::fitSettingsFromJson(settings_json, family);

  io::Manifest manifest;
  manifest.stage = "fit";
  manifest.config = {{"family", fit::toString(family)}, {"settings", settings_json}};
  manifest.inputs.push_back(io::recordFile(settings_path));
  std::vector<fit::CaseData> cases;
  json inputs = json::array(), excluded_unsteady = json::array(), included_unsteady = json::array();
  for (const std::string& manifest_path : cli.positional()) {
    const io::Manifest rheology_manifest = io::readVerifiedManifest(manifest_path);
    const std::string h5 = io::outputEndingIn(rheology_manifest, ".h5", manifest_path);
    manifest.inputs.push_back(io::recordFile(manifest_path));
    manifest.inputs.push_back(io::recordFile(h5));
    if (!rheology_manifest.extra.contains("steady") || !rheology_manifest.extra["steady"].is_boolean())
      throw std::runtime_error(manifest_path + " has no extra.steady label (made by an older transform?)");
    const bool steady = rheology_manifest.extra["steady"].get<bool>();
    if (!steady && !cli.has("--include-unsteady")) {
      excluded_unsteady.push_back(manifest_path);
      std::cerr << "warning: " << manifest_path << " is not steady: left out of the fits\n";
      continue;
    }
    if (!steady) included_unsteady.push_back(manifest_path);  // --include-unsteady: fitted, and labelled
    cases.push_back(io::readFitCase(h5, family));
    inputs.push_back({{"manifest", manifest_path}, {"rheology", h5}, {"steady", steady},
                      {"label", cases.back().label}, {"control", cases.back().control},
                      {"layer_height", cases.back().layer_height},
                      {"roi_points", cases.back().points.size()}});
  }

  const fit::CorrelationSet set = fit::fitCorrelations(family, cases, settings);

  const std::string stem = io::pathStem(out);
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
    json entry = io::fitToJson(f);
    std::vector<std::vector<double>> points;
    for (std::size_t k = 0; k < f.points_used.size(); ++k) {
      const fit::DataPoint& p = f.points_used[k];
      points.push_back({p.x, p.y, p.se, f.points_control[k]});
    }
    const std::string points_file = stem + "_" + f.name + "_points.dat";
    const std::string curve_file = stem + "_" + f.name + "_curve.dat";
    writeText(points_file, io::formatTable("# " + f.x_quantity + " " + f.y_quantity + " se case", points));
    writeText(curve_file, io::formatTable("# " + f.x_quantity + " " + f.y_quantity + " case  (" +
                                          f.formula + ")", io::curveRows(f.curve)));
    if (!f.residuals_z.empty()) {
      std::vector<std::vector<double>> residuals;
      for (std::size_t k = 0; k < f.points_used.size(); ++k)
        residuals.push_back({f.points_used[k].x, f.residuals_z[k], f.points_control[k]});
      const std::string residuals_file = stem + "_" + f.name + "_residuals.dat";
      writeText(residuals_file, io::formatTable("# " + f.x_quantity + " (y - f)/se case", residuals));
      entry["residuals_file"] = residuals_file;
    }
    entry["points_file"] = points_file;
    entry["curve_file"] = curve_file;
    fits[f.name] = entry;
  }
  const fit::DerivedPredictions& d = set.derived;
  json derived = {{"reynolds_shear_fitted", io::rangeToJson(d.reynolds_shear_fitted)},
                  {"reynolds_shear_roi", io::rangeToJson(d.reynolds_shear_roi)},
                  {"reynolds", io::rangeToJson(d.reynolds)},
                  {"reynolds_above_one", d.reynolds_above_one},
                  {"reynolds_length", d.reynolds_length}};
  if (d.has_mu_from_eta_hat) {
    const std::string file = stem + "_mu_from_eta_hat_curve.dat";
    writeText(file, io::formatTable("# I mu case  (mu = I^(2-n)/m, eta_hat fit)", io::curveRows(d.mu_from_eta_hat)));
    derived["mu_from_eta_hat"] = {{"m", d.m}, {"n", d.n}, {"curve_file", file}};
  }
  if (d.has_mu_from_profile) {
    const std::string file = stem + "_mu_from_profile_curve.dat";
    writeText(file, io::formatTable("# I mu case  (mu = I^(2-n)/m, n of the joint profile fit)",
                                io::curveRows(d.mu_from_profile)));
    derived["mu_from_profile"] = {{"n", d.n_profile}, {"curve_file", file}};
  }
  const json result = {{"family", fit::toString(family)}, {"inputs", inputs},
                       {"excluded_unsteady", excluded_unsteady}, {"included_unsteady", included_unsteady},
                       {"settings", settings_json}, {"fit_status", status_lists},
                       {"fit_goodness", goodness_lists},
                       {"fits", fits}, {"derived", derived}};
  writeText(out, result.dump(2) + "\n");

  for (const std::string& path : written) manifest.outputs.push_back(io::recordFile(path));
  manifest.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  manifest.extra = {{"fits", set.fits.size()}, {"fits_failed", n_failed},
                    {"fits_without_covariance", n_no_covariance}, {"cases", cases.size()},
                    {"excluded_unsteady", excluded_unsteady}, {"included_unsteady", included_unsteady},
                    {"fits_poor", goodness_lists["poor"].size()}};
  io::writeManifest(stem + ".manifest.json", manifest);
  if (n_failed > 0 && cli.has("--strict")) {
    std::cerr << "error: " << n_failed << " of " << set.fits.size()
              << " fits failed (--strict)\n";
    return 1;
  }
  return 0;
}

int main(int argc, char** argv) { return io::runReportingErrors(argc, argv, run); }
