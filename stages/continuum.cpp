// continuum: settings (+ optional fits.json) -> CONTINUUM.h5 + CONTINUUM.manifest.json and
// gnuplot-ready text files. Solves the power-law continuum (src/continuum) for the inclined
// flow at every angle of the settings and for the bin at every outlet, plus the grid and
// regularisation checks of the bin solver.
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
#include "io/atomic_file.hpp"
#include "io/cli.hpp"
#include "io/h5_file.hpp"
#include "io/manifest.hpp"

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
    "<stem>_bin_D<D>_centreline.dat, <stem>_mass_flow_rate.dat, <stem>_grid_convergence.dat,\n"
    "each written to a .tmp and renamed when complete.\n"
    "\n"
    "Options:\n"
    "  --settings PATH   continuum settings JSON\n"
    "  --fits PATH       a fits.json of the fit stage (repeatable: bin and incline)\n"
    "  --out PATH        output HDF5 file\n"
    "  --help            this text\n";

// ---- settings -----------------------------------------------------------------------

double number(const json& j, const std::string& key, const std::string& where) {
  if (!j.contains(key) || !j.at(key).is_number()) {
    throw std::runtime_error("settings " + where + "." + key + " = " +
                             (j.contains(key) ? j.at(key).dump() : std::string("(missing)")) +
                             " must be a number");
  }
  return j.at(key).get<double>();
}

// The law of each system comes from that system's own fits, or the system is not
// solved: no published value stands in (issue 20). `why` says what is missing.
struct SystemLaw {
  std::optional<continuum::ContinuumLaw> law;
  json sources = json::object();
  std::string why = "no fits given";
};
struct Laws {
  SystemLaw incline, bin;
};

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

// One family's fits (its "family" says bin or incline) -> that system's law, when its
// eta_hat and phi fits exist and the law they make is admissible (continuum::validate).
void applyFits(const std::string& path, const json& settings, Laws* laws) {
  const json j = json::parse(io::readText(path));
  const std::string family = j.value("family", "");
  if (family != "bin" && family != "incline") {
    throw std::runtime_error("fits " + path + ": family = '" + family + "' must be bin or incline");
  }
  const json& fits = j.at("fits");
  SystemLaw& target = family == "bin" ? laws->bin : laws->incline;
  const json& c = settings.at("constants");
  continuum::ContinuumLaw law;
  law.constants = {number(c, "density", "constants"), number(c, "diameter", "constants"),
                   number(c, "gravity", "constants")};
  const json* eta = usableParams(fits, "eta_hat");
  const json* phi = family == "incline" ? usableParams(fits, "phi") : usableParams(fits, "phi_low_I");
  const json* phi_high = family == "incline" ? phi : usableParams(fits, "phi_high_I");
  if (!eta || !phi || !phi_high) {
    target.why = "undetermined: " + path + " has no usable " +
                 (!eta ? std::string("eta_hat") : family == "incline" ? std::string("phi") : std::string("phi_low_I/phi_high_I")) +
                 " fit";
    target.sources = {{"eta_hat", eta ? path : "none"}, {"phi", phi && phi_high ? path : "none"}};
    std::cerr << "continuum: warning: the " << family << " is not solved: " << target.why << "\n";
    return;
  }
  law.viscosity = {paramValue(*eta, "m", path + " eta_hat"), paramValue(*eta, "n", path + " eta_hat")};
  law.solid_fraction.low = fittedBranch(*phi, path + " phi");
  law.solid_fraction.high = fittedBranch(*phi_high, path + " phi");
  if (family == "bin") law.solid_fraction.split = number(settings.at("bin"), "phi_split_I", "bin");
  try {
    continuum::validate(law);
  } catch (const std::exception& e) {
    target.why = std::string("undetermined: the law of ") + path + " is not admissible (" + e.what() + ")";
    target.sources = {{"eta_hat", path}, {"phi", path}};
    std::cerr << "continuum: warning: the " << family << " is not solved: " << target.why << "\n";
    return;
  }
  target.law = law;
  target.why.clear();
  target.sources = {{"eta_hat", path}, {"phi", path}};
}

continuum::BinFlowSettings binSettings(const json& b, double outlet) {
  continuum::BinFlowSettings s;
  s.geometry = {number(b, "width", "bin"), number(b, "fill_height", "bin"), outlet, number(b, "thickness", "bin")};
  s.grid_spacing = number(b, "grid_spacing", "bin");
  const std::string base = b.value("base", "");
  if (base == "no_slip") {
    s.base = continuum::BaseFriction::kNoSlip;
  } else if (base == "free_slip") {
    s.base = continuum::BaseFriction::kFreeSlip;
  } else {
    throw std::runtime_error("settings bin.base = '" + base + "' must be no_slip or free_slip");
  }
  s.regularisation_shear_rate = number(b, "regularisation_shear_rate", "bin");
  s.pressure_floor = number(b, "pressure_floor", "bin");
  s.initial_shear_rate = number(b, "initial_shear_rate", "bin");
  if (!b.contains("inertia") || !b.at("inertia").is_boolean()) {
    throw std::runtime_error("settings bin.inertia must be true or false");
  }
  s.inertia = b.at("inertia").get<bool>();
  s.max_iterations = static_cast<int>(number(b, "max_iterations", "bin"));
  s.tolerance = number(b, "tolerance", "bin");
  s.relaxation = number(b, "relaxation", "bin");
  return s;
}

// ---- output helpers -------------------------------------------------------------------

std::string stemOf(const std::string& out) {
  const std::filesystem::path p(out);
  return (p.parent_path() / p.stem()).string();
}

std::string fmt(double x) {
  std::ostringstream s;
  s << std::setprecision(10) << x;
  return s.str();
}

std::string outletName(double outlet) {
  std::ostringstream s;
  s << "D" << outlet;
  return s.str();
}

double speed(const continuum::BinFlowResult& r, std::size_t k) {
  return std::hypot(r.velocity[2 * k], r.velocity[2 * k + 1]);
}

}  // namespace

int main(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  io::CommandLine cli(argc, argv, kUsage, {"--settings", "--fits", "--out"});
  try {
    const std::string settings_path = cli.get("--settings");
    const std::string out = cli.get("--out");
    const std::string stem = stemOf(out);
    const json settings = json::parse(io::readText(settings_path));

    io::Manifest manifest;
    manifest.stage = "continuum";
    manifest.inputs.push_back(io::recordFile(settings_path));
    Laws laws;
    for (const std::string& f : cli.getAll("--fits")) {
      applyFits(f, settings, &laws);
      manifest.inputs.push_back(io::recordFile(f));
    }
    const auto lawJson = [](const SystemLaw& s) {
      if (!s.law) return json{{"solved", false}, {"why", s.why}, {"sources", s.sources}};
      const continuum::ContinuumLaw& l = *s.law;
      return json{{"solved", true}, {"m", l.viscosity.m}, {"n", l.viscosity.n},
                  {"phi_low", {l.solid_fraction.low.phi_m, l.solid_fraction.low.r, l.solid_fraction.low.s}},
                  {"phi_high", {l.solid_fraction.high.phi_m, l.solid_fraction.high.r, l.solid_fraction.high.s}},
                  {"phi_split_I", l.solid_fraction.split}, {"sources", s.sources}};
    };
    const json law_record = {{"incline", lawJson(laws.incline)}, {"bin", lawJson(laws.bin)}};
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
    is.layer_height = number(inc, "layer_height", "incline");
    is.samples = static_cast<int>(number(inc, "samples", "incline"));
    std::vector<continuum::InclinedFlowProfile> profiles;
    if (!laws.incline.law) {  // not solved: the file says why, the data stay empty
      h5.writeString("incline/undetermined", laws.incline.why);
      const std::string file = stem + "_incline_profiles.dat";
      io::writeTextAtomically(file, "# incline not solved: " + laws.incline.why + "\n");
      written.push_back(file);
      summary["incline"] = {{"solved", false}, {"why", laws.incline.why}};
    }
    for (double a : angles) {
      if (!laws.incline.law) break;
      is.angle_deg = a;
      profiles.push_back(continuum::solveInclinedFlow(*laws.incline.law, is));
    }
    if (laws.incline.law) {
      std::vector<double> vx, inertial, phi, surface, rate;
      std::ostringstream text;
      text << "# y v_x(y) for theta =";
      for (double a : angles) text << " " << a;
      text << " deg (continuum, H = " << is.layer_height << ")\n";
      for (int k = 0; k < is.samples; ++k) {
        text << fmt(profiles.front().height[k]);
        for (const auto& p : profiles) text << " " << fmt(p.velocity[k]);
        text << "\n";
      }
      for (const auto& p : profiles) {
        vx.insert(vx.end(), p.velocity.begin(), p.velocity.end());
        inertial.push_back(p.inertial_number);
        phi.push_back(p.solid_fraction);
        surface.push_back(p.surface_velocity);
        rate.push_back(p.mass_flow_rate_per_width);
      }
      h5.writeDoubles("incline/angles_deg", angles, {angles.size()});
      h5.writeDoubles("incline/y", profiles.front().height, {profiles.front().height.size()});
      h5.writeDoubles("incline/v_x", vx, {angles.size(), profiles.front().height.size()});
      h5.writeDoubles("incline/inertial_number", inertial, {angles.size()});
      h5.writeDoubles("incline/solid_fraction", phi, {angles.size()});
      h5.writeDoubles("incline/surface_velocity", surface, {angles.size()});
      h5.writeDoubles("incline/mass_flow_rate_per_width", rate, {angles.size()});
      const std::string file = stem + "_incline_profiles.dat";
      io::writeTextAtomically(file, text.str());
      written.push_back(file);
      summary["incline"] = {{"angles_deg", angles}, {"inertial_number", inertial}, {"surface_velocity", surface}};
    }

    // Bin flow per outlet (not solved without the bin's own law: the files say why).
    const json& b = settings.at("bin");
    const std::vector<double> outlets = b.at("outlets").get<std::vector<double>>();
    if (!laws.bin.law) {
      h5.writeString("bin/undetermined", laws.bin.why);
      std::vector<std::string> files = {stem + "_mass_flow_rate.dat", stem + "_grid_convergence.dat"};
      for (double outlet : outlets)
        for (const char* suffix : {"_field.dat", "_outlet.dat", "_centreline.dat"})
          files.push_back(stem + "_bin_" + outletName(outlet) + suffix);
      for (const std::string& file : files) {
        io::writeTextAtomically(file, "# bin not solved: " + laws.bin.why + "\n");
        written.push_back(file);
      }
      summary["bin"] = {{"solved", false}, {"why", laws.bin.why}};
    } else {
    std::vector<double> rates, rates_per_l, volume_rates;
    std::ostringstream rate_text;
    rate_text << "# D_o mass_flow_rate_per_thickness mass_flow_rate(x L) volume_rate iterations converged\n";
    json bins = json::array();
    std::vector<continuum::BinFlowResult> solved;  // kept: the checks reuse the check outlet's solve
    for (double outlet : outlets) {
      solved.push_back(continuum::solveBinFlow(*laws.bin.law, binSettings(b, outlet)));
      const continuum::BinFlowResult& r = solved.back();
      const continuum::MacGrid& g = r.grid;
      const std::string name = "bin/" + outletName(outlet) + "/";
      std::vector<double> x, y;
      for (int i = 0; i < g.nx; ++i) x.push_back(g.cellX(i));
      for (int j = 0; j < g.ny; ++j) y.push_back(g.cellY(j));
      const io::Shape field = {static_cast<std::size_t>(g.ny), static_cast<std::size_t>(g.nx)};
      h5.writeDoubles(name + "grid/x", x, {x.size()});
      h5.writeDoubles(name + "grid/y", y, {y.size()});
      h5.writeDoubles(name + "velocity", r.velocity, {field[0], field[1], 2});
      h5.writeDoubles(name + "pressure", r.pressure, field);
      h5.writeDoubles(name + "viscosity", r.viscosity, field);
      h5.writeDoubles(name + "shear_rate", r.shear_rate, field);
      h5.writeDoubles(name + "inertial_number", r.inertial_number, field);
      h5.writeDoubles(name + "solid_fraction", r.solid_fraction, field);
      h5.writeDoubles(name + "outlet/x", r.outlet_x, {r.outlet_x.size()});
      h5.writeDoubles(name + "outlet/v_y", r.outlet_velocity, {r.outlet_velocity.size()});
      h5.writeScalar(name + "mass_flow_rate_per_thickness", r.mass_flow_rate_per_thickness);
      h5.writeScalar(name + "mass_flow_rate", r.mass_flow_rate);
      h5.writeScalar(name + "volume_flow_rate", r.inflow_volume_rate);
      h5.writeScalar(name + "iterations", r.iterations);
      h5.writeScalar(name + "converged", r.converged ? 1.0 : 0.0);
      h5.writeDoubles(name + "picard_change", r.change_history, {r.change_history.size()});

      std::ostringstream f, o, c;
      f << "# x y v_x v_y |v| P eta phi I  (D_o = " << outlet << "; blank line between rows of y)\n";
      for (int j = 0; j < g.ny; ++j) {
        for (int i = 0; i < g.nx; ++i) {
          const std::size_t k = g.cell(i, j);
          f << fmt(x[i]) << " " << fmt(y[j]) << " " << fmt(r.velocity[2 * k]) << " " << fmt(r.velocity[2 * k + 1])
            << " " << fmt(speed(r, k)) << " " << fmt(r.pressure[k]) << " " << fmt(r.viscosity[k]) << " "
            << fmt(r.solid_fraction[k]) << " " << fmt(r.inertial_number[k]) << "\n";
        }
        f << "\n";
      }
      o << "# x v_y on the open base faces (D_o = " << outlet << ")\n";
      for (std::size_t k = 0; k < r.outlet_x.size(); ++k) o << fmt(r.outlet_x[k]) << " " << fmt(r.outlet_velocity[k]) << "\n";
      // Centreline: the column whose centre is nearest x = 0 (on x = 0 itself when D_o/dx is odd).
      int centre = 0;
      for (int i = 0; i < g.nx; ++i) centre = std::abs(x[i]) < std::abs(x[centre]) ? i : centre;
      c << "# y v_y at x = " << x[centre] << " (D_o = " << outlet << ")\n";
      for (int j = 0; j < g.ny; ++j) c << fmt(y[j]) << " " << fmt(r.velocity[2 * g.cell(centre, j) + 1]) << "\n";
      for (const auto& [suffix, text] : {std::pair<std::string, std::string>{"_field.dat", f.str()},
                                         {"_outlet.dat", o.str()}, {"_centreline.dat", c.str()}}) {
        const std::string file = stem + "_bin_" + outletName(outlet) + suffix;
        io::writeTextAtomically(file, text);
        written.push_back(file);
      }
      rates.push_back(r.mass_flow_rate_per_thickness);
      rates_per_l.push_back(r.mass_flow_rate);
      volume_rates.push_back(r.inflow_volume_rate);
      rate_text << outlet << " " << fmt(r.mass_flow_rate_per_thickness) << " " << fmt(r.mass_flow_rate) << " "
                << fmt(r.inflow_volume_rate) << " " << r.iterations << " " << (r.converged ? 1 : 0) << "\n";
      bins.push_back({{"outlet", outlet}, {"mass_flow_rate", r.mass_flow_rate},
                      {"mass_flow_rate_per_thickness", r.mass_flow_rate_per_thickness},
                      {"iterations", r.iterations}, {"converged", r.converged}, {"final_change", r.final_change},
                      {"max_reynolds_grain", r.max_reynolds_grain}});
      if (!r.converged) std::cerr << "warning: bin D_o = " << outlet << " did not converge (change " << r.final_change << ")\n";
    }
    h5.writeDoubles("bin/outlets", outlets, {outlets.size()});
    h5.writeDoubles("bin/mass_flow_rate_per_thickness", rates, {rates.size()});
    h5.writeDoubles("bin/mass_flow_rate", rates_per_l, {rates_per_l.size()});
    h5.writeDoubles("bin/volume_flow_rate", volume_rates, {volume_rates.size()});
    {
      const std::string file = stem + "_mass_flow_rate.dat";
      io::writeTextAtomically(file, rate_text.str());
      written.push_back(file);
    }
    summary["bin"] = bins;

    // Checks on one outlet: grid refinement and the regularisation gdot_0.
    const json& checks = settings.at("checks");
    const double check_outlet = number(checks, "outlet", "checks");
    const continuum::BinFlowResult* check_solved = nullptr;
    for (std::size_t k = 0; k < outlets.size(); ++k) check_solved = outlets[k] == check_outlet ? &solved[k] : check_solved;
    const auto solveCheck = [&](const continuum::BinFlowSettings& s) {
      const continuum::BinFlowSettings main_settings = binSettings(b, check_outlet);
      if (check_solved && s.grid_spacing == main_settings.grid_spacing &&
          s.regularisation_shear_rate == main_settings.regularisation_shear_rate) {
        return *check_solved;
      }
      return continuum::solveBinFlow(*laws.bin.law, s);
    };
    const std::vector<double> spacings = checks.at("grid_spacings").get<std::vector<double>>();
    std::vector<double> grid_rates;
    std::ostringstream grid_text;
    grid_text << "# grid_spacing mass_flow_rate(x L) relative_change_to_previous (D_o = " << check_outlet << ")\n";
    for (double h : spacings) {
      json bh = b;
      bh["grid_spacing"] = h;
      grid_rates.push_back(solveCheck(binSettings(bh, check_outlet)).mass_flow_rate);
      const double change = grid_rates.size() > 1 ? grid_rates.back() / grid_rates[grid_rates.size() - 2] - 1.0 : 0.0;
      grid_text << h << " " << fmt(grid_rates.back()) << " " << fmt(change) << "\n";
    }
    h5.writeDoubles("checks/grid/spacing", spacings, {spacings.size()});
    h5.writeDoubles("checks/grid/mass_flow_rate", grid_rates, {grid_rates.size()});
    {
      const std::string file = stem + "_grid_convergence.dat";
      io::writeTextAtomically(file, grid_text.str());
      written.push_back(file);
    }
    const double factor = number(checks, "regularisation_factor", "checks");
    continuum::BinFlowSettings reference = binSettings(b, check_outlet);
    continuum::BinFlowSettings altered = reference;
    altered.regularisation_shear_rate *= factor;
    const continuum::BinFlowResult r0 = solveCheck(reference);
    const continuum::BinFlowResult r1 = solveCheck(altered);
    // Flowing region: gdot > 10 gdot_0, where gdot_reg = gdot to within 0.5 %.
    double max_speed_change = 0.0;
    for (std::size_t k = 0; k < r0.shear_rate.size(); ++k) {
      if (r0.shear_rate[k] <= 10.0 * reference.regularisation_shear_rate) continue;
      max_speed_change = std::max(max_speed_change, std::abs(speed(r1, k) / speed(r0, k) - 1.0));
    }
    const double rate_change = r1.mass_flow_rate / r0.mass_flow_rate - 1.0;
    h5.writeScalar("checks/regularisation/shear_rate", reference.regularisation_shear_rate);
    h5.writeScalar("checks/regularisation/altered_shear_rate", altered.regularisation_shear_rate);
    h5.writeScalar("checks/regularisation/mass_flow_rate_change", rate_change);
    h5.writeScalar("checks/regularisation/max_speed_change_flowing", max_speed_change);
    summary["checks"] = {{"outlet", check_outlet}, {"grid_spacings", spacings}, {"grid_mass_flow_rate", grid_rates},
                         {"regularisation", {{"gdot_0", reference.regularisation_shear_rate},
                                             {"altered_gdot_0", altered.regularisation_shear_rate},
                                             {"mass_flow_rate_change", rate_change},
                                             {"max_speed_change_where_gdot_above_10_gdot_0", max_speed_change}}}};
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
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
