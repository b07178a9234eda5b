// continuum: settings (+ optional fits.json) -> CONTINUUM.h5 + CONTINUUM.manifest.json and
// gnuplot-ready text files. Solves the power-law continuum (src/continuum) for the inclined
// flow at every angle of the settings and for the bin at every outlet, plus the discharge's
// sensitivity to the grid, the regularisation and the base.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "continuum/bin_flow.hpp"
#include "continuum/inclined_flow.hpp"
#include "continuum/sensitivity.hpp"
#include "io/atomic_file.hpp"
#include "io/cli.hpp"
#include "io/h5_file.hpp"
#include "io/continuum_laws.hpp"
#include "io/continuum_output.hpp"
#include "io/manifest.hpp"
#include "io/settings_reader.hpp"
#include "io/stage_inputs.hpp"

namespace {

using nlohmann::json;

const char* kUsage =
    "continuum --settings data/<profile>/continuum.json [--fits FITS.json]... --out CONTINUUM.h5\n"
    "\n"
    "Solves the paper's continuum model (an isochoric power-law fluid, sigma = P I - 2 eta D,\n"
    "1/eta_hat = m I^n, phi = phi_m - r I^s; src/continuum) for\n"
    "  - the steady fully developed inclined flow at every angle of incline.angles_deg,\n"
    "  - the steady 2D bin flow at every outlet width of bin.outlets (MAC finite volumes,\n"
    "    Picard on eta, Eigen SparseLU), with a grid-refinement and a regularisation check.\n"
    "Each system's law comes from its own fits (--fits, one file per family: its \"family\"\n"
    "says bin or incline; fits eta_hat.params.m/n.value, phi or phi_low_I/phi_high_I). A\n"
    "system whose fits are missing, failed or give an inadmissible law is not solved: its\n"
    "files hold one line saying why, and \"law\" in the output records it. No published\n"
    "value stands in.\n"
    "\n"
    "Writes CONTINUUM.h5 (incline/..., bin/D<D>/..., bin/mass_flow_rate, checks/...; see the\n"
    "report of issue 9 or the code), CONTINUUM.manifest.json and beside them\n"
    "<stem>_incline_profiles.dat, <stem>_bin_D<D>_field.dat, <stem>_bin_D<D>_outlet.dat,\n"
    "<stem>_bin_D<D>_centreline.dat, <stem>_mass_flow_rate.dat, <stem>_sensitivity.dat|tex (the\n"
    "discharge of checks.outlet as the grid, gdot_0, P_floor and the base are varied one at a time),\n"
    "each written to a .tmp and renamed when complete.\n"
    "\n"
    "Options:\n"
    "  --settings PATH   continuum settings JSON\n"
    "  --fits PATH       a fits.json of the fit stage (repeatable: bin and incline)\n"
    "  --out PATH        output HDF5 file\n"
    "  --help            this text\n";

// ---- output helpers -------------------------------------------------------------------

const auto fmt = io::continuumNumber;

std::string outletName(double outlet) {
  std::ostringstream s;
  s << "D" << outlet;
  return s.str();
}


}  // namespace

int run(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  io::CommandLine cli(argc, argv, kUsage, {"--settings", "--fits", "--out"});
  const std::string settings_path = cli.get("--settings");
  const std::string out = cli.get("--out");
  const std::string stem = io::pathStem(out);
  const json settings = json::parse(io::readText(settings_path));

  io::Manifest manifest;
  manifest.stage = "continuum";
  manifest.inputs.push_back(io::recordFile(settings_path));
  io::Laws laws;
  for (const std::string& f : cli.getAll("--fits")) {
    io::applyFits(f, settings, &laws);
    manifest.inputs.push_back(io::recordFile(f));
  }
  const json law_record = {{"incline", io::lawToJson(laws.incline)}, {"bin", io::lawToJson(laws.bin)},
                           {"incline_jop", io::lawToJson(laws.incline_jop)}, {"bin_jop", io::lawToJson(laws.bin_jop)}};
  manifest.config = {{"settings", settings}, {"law", law_record}};

  std::vector<std::string> written;
  const std::string tmp = io::temporaryPath(out);
  io::H5Writer h5(tmp);
  h5.writeString("config", settings.dump());
  h5.writeString("law", law_record.dump());
  json summary = json::object();

  // Inclined flow: v_x(y) per angle.
  const json& inc = settings.at("incline");
  const std::vector<double> angles = inc.at("angles_deg").get<std::vector<double>>();
  continuum::InclinedFlowSettings is;
  is.layer_height = io::settings::requiredNumber(inc, "layer_height", "incline");
  is.samples = static_cast<int>(io::settings::requiredNumber(inc, "samples", "incline"));
  std::vector<continuum::InclinedFlowProfile> profiles;
  if (!laws.incline.law) {  // not solved: the file says why, the data stay empty
    h5.writeString("incline/undetermined", laws.incline.why);
    const std::string file = stem + "_incline_profiles.dat";
    io::writeTextAtomically(file, "# incline not solved: " + laws.incline.why + "\n");
    written.push_back(file);
    summary["incline"] = {{"solved", false}, {"why", laws.incline.why}};
  }
  const double settings_height = is.layer_height;
  std::vector<double> heights, surface_se;  // surface_se: the law's own error (delta method on the fits)
  json height_sources = json::array();
  for (double a : angles) {  // each angle's layer at the DEM's measured height
    if (!laws.incline.law) break;
    is.angle_deg = a;
    std::string source;
    is.layer_height = io::measuredHeight(laws.incline, a, settings_height, &source);
    heights.push_back(is.layer_height);
    height_sources.push_back(source);
    profiles.push_back(continuum::solveInclinedFlow(*laws.incline.law, is));
    surface_se.push_back(continuum::propagatedStandardError(
        *laws.incline.law, laws.incline.covariance,
        [&](const continuum::ContinuumLaw& l) { return continuum::solveInclinedFlow(l, is).surface_velocity; }));
  }
  if (laws.incline.law) {
    std::vector<double> vx, inertial, ratio, phi, surface, rate;
    for (const auto& p : profiles) {
      vx.insert(vx.end(), p.velocity.begin(), p.velocity.end());
      inertial.push_back(p.inertial_number);
      ratio.push_back(p.normal_stress_ratio);
      phi.push_back(p.solid_fraction);
      surface.push_back(p.surface_velocity);
      rate.push_back(p.mass_flow_rate_per_width);
    }
    h5.writeDoubles("incline/angles_deg", angles, {angles.size()});
    std::vector<double> ys;
    for (const auto& p : profiles) ys.insert(ys.end(), p.height.begin(), p.height.end());
    h5.writeDoubles("incline/y", ys, {angles.size(), profiles.front().height.size()});
    h5.writeDoubles("incline/layer_height", heights, {angles.size()});
    h5.writeDoubles("incline/v_x", vx, {angles.size(), profiles.front().height.size()});
    h5.writeDoubles("incline/inertial_number", inertial, {angles.size()});
    h5.writeDoubles("incline/normal_stress_ratio", ratio, {angles.size()});
    h5.writeDoubles("incline/solid_fraction", phi, {angles.size()});
    h5.writeDoubles("incline/surface_velocity", surface, {angles.size()});
    h5.writeDoubles("incline/surface_velocity_law_se", surface_se, {angles.size()});
    h5.writeDoubles("incline/mass_flow_rate_per_width", rate, {angles.size()});
    const std::string file = stem + "_incline_profiles.dat";
    io::writeTextAtomically(file, io::inclineProfilesText(angles, profiles, is.samples));
    written.push_back(file);
    summary["incline"] = {{"angles_deg", angles}, {"layer_height", heights}, {"layer_height_source", height_sources},
                          {"inertial_number", inertial}, {"normal_stress_ratio_P_y_by_P", ratio},
                          {"surface_velocity", surface}, {"surface_velocity_law_se", surface_se}};
  }

  // Bin flow per outlet (not solved without the bin's own law: the files say why).
  const json& b = settings.at("bin");
  const std::vector<double> outlets = b.at("outlets").get<std::vector<double>>();
  if (!laws.bin.law) {
    h5.writeString("bin/undetermined", laws.bin.why);
    std::vector<std::string> files = {stem + "_mass_flow_rate.dat", stem + "_sensitivity.dat", stem + "_sensitivity.tex"};
    for (double outlet : outlets)
      for (const char* suffix : {"_field.dat", "_outlet.dat", "_centreline.dat"})
        files.push_back(stem + "_bin_" + outletName(outlet) + suffix);
    for (const std::string& file : files) {
      io::writeTextAtomically(file, io::endsWith(file, ".tex")
                                        ? "\\emph{The bin was not solved:} \\texttt{\\detokenize{" + laws.bin.why + "}}\n"
                                        : "# bin not solved: " + laws.bin.why + "\n");
      written.push_back(file);
    }
    summary["bin"] = {{"solved", false}, {"why", laws.bin.why}};
  } else {
    std::vector<double> rates, rates_per_l, volume_rates;
    std::ostringstream rate_text;
    rate_text << "# D_o mass_flow_rate_per_thickness mass_flow_rate(x L) volume_rate iterations converged\n";
    json bins = json::array();
    std::vector<continuum::BinFlowResult> solved;  // kept: the checks reuse the check outlet's solve
    const json& checks = settings.at("checks");
    const double check_outlet = io::settings::requiredNumber(checks, "outlet", "checks");
    std::string check_source;
    const json check_bin = io::binAtMeasuredFill(laws.bin, b, check_outlet, &check_source);
    const std::vector<continuum::SensitivityVariant> variants = io::sensitivityVariants(checks, check_bin);
    const bool check_outlet_solved = std::find(outlets.begin(), outlets.end(), check_outlet) != outlets.end();
    io::SolveProgress progress(static_cast<int>(outlets.size() * (laws.bin_jop.law ? 2 : 1) + variants.size() -
                                                (check_outlet_solved ? 1 : 0)));
    for (double outlet : outlets) {
      std::string fill_source;
      const json b_case = io::binAtMeasuredFill(laws.bin, b, outlet, &fill_source);
      solved.push_back(continuum::solveBinFlow(*laws.bin.law, io::binSettings(b_case, outlet)));
      const continuum::BinFlowResult& r = solved.back();
      progress.done("bin D_o = " + outletName(outlet).substr(1) + ", power law", r);
      io::writeBinSolution(h5, "bin/" + outletName(outlet) + "/", r);
      for (const auto& [suffix, text] : io::binSolutionTexts(r, outlet)) {
        const std::string file = stem + "_bin_" + outletName(outlet) + suffix;
        io::writeTextAtomically(file, text);
        written.push_back(file);
      }
      rates.push_back(r.mass_flow_rate_per_thickness);
      rates_per_l.push_back(r.mass_flow_rate);
      volume_rates.push_back(r.inflow_volume_rate);
      rate_text << outlet << " " << fmt(r.mass_flow_rate_per_thickness) << " " << fmt(r.mass_flow_rate) << " "
                << fmt(r.inflow_volume_rate) << " " << r.iterations << " " << (r.converged ? 1 : 0) << "\n";
      const continuum::BeyondRange beyond = continuum::outflowBeyond(r, laws.bin.fitted_I_max);
      h5.writeScalar("bin/" + outletName(outlet) + "/max_inertial_number", beyond.max_inertial_number);
      h5.writeScalar("bin/" + outletName(outlet) + "/outflow_share_beyond_fit", beyond.outflow_share);
      bins.push_back({{"outlet", outlet}, {"mass_flow_rate", r.mass_flow_rate},
                      {"fill_height", b_case["fill_height"]}, {"fill_height_source", fill_source},
                      {"max_inertial_number", beyond.max_inertial_number},
                      {"outflow_share_beyond_fitted_I", beyond.outflow_share},
                      {"mass_flow_rate_per_thickness", r.mass_flow_rate_per_thickness},
                      {"iterations", r.iterations}, {"converged", r.converged}, {"final_change", r.final_change},
                      {"max_reynolds_grain", r.max_reynolds_grain}});
      if (!r.converged) std::cerr << "warning: bin D_o = " << outlet << " did not converge (change " << r.final_change << ")\n";
    }
    h5.writeDoubles("bin/outlets", outlets, {outlets.size()});
    h5.writeScalar("bin/fitted_I_max", laws.bin.fitted_I_max);
    h5.writeDoubles("bin/mass_flow_rate_per_thickness", rates, {rates.size()});
    h5.writeDoubles("bin/mass_flow_rate", rates_per_l, {rates_per_l.size()});
    h5.writeDoubles("bin/volume_flow_rate", volume_rates, {volume_rates.size()});
    {
      const std::string file = stem + "_mass_flow_rate.dat";
      io::writeTextAtomically(file, rate_text.str());
      written.push_back(file);
    }
    summary["bin"] = bins;

    // The alternative law (the fitted Jop mu(I), same phi(I)) on every outlet and angle.
    summary["jop"] = io::solveAlternative(laws.bin_jop, laws.incline_jop, b, inc, outlets, angles, &h5, &progress);

    // Sensitivity on one outlet: grid, gdot_0, P_floor and base, each varied alone.
    const continuum::BinFlowResult* check_solved = nullptr;
    for (std::size_t k = 0; k < outlets.size(); ++k) check_solved = outlets[k] == check_outlet ? &solved[k] : check_solved;
    const std::vector<continuum::SensitivityRow> rows = continuum::runSensitivity(
        *laws.bin.law, variants, check_solved,
        [&](const continuum::SensitivityVariant& v, const continuum::BinFlowResult& r) {
          progress.done("sensitivity " + v.parameter + " " + v.value, r);
        });
    io::writeSensitivity(h5, rows);
    for (const auto& [suffix, text] : io::sensitivityTexts(rows, check_outlet)) {
      io::writeTextAtomically(stem + suffix, text);
      written.push_back(stem + suffix);
    }
    summary["sensitivity"] = io::sensitivityToJson(rows, check_outlet);
  }
  h5.close();
  io::commitFile(tmp, out);

  manifest.outputs.push_back(io::recordFile(out));
  for (const std::string& path : written) manifest.outputs.push_back(io::recordFile(path));
  manifest.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  manifest.extra = summary;
  io::writeManifest(stem + ".manifest.json", manifest);
  std::cout << summary.dump(2) << "\n";
  return 0;
}

int main(int argc, char** argv) { return io::runReportingErrors(argc, argv, run); }
