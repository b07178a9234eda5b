// transform: FIELDS.manifest.json -> RHEOLOGY.h5 + RHEOLOGY.dat + RHEOLOGY.manifest.json
// (doc/DESIGN.md Sec. 1 and 5). Every derived quantity of the paper at every grid point of the
// z-averaged fields, its jackknife standard error across runs, the free surface and
// the region-of-interest mask. The physics is in src/rheology; this file reads,
// calls and writes.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/cli.hpp"
#include "io/h5_file.hpp"
#include "io/manifest.hpp"
#include "io/number_text.hpp"
#include "io/rheology_fields.hpp"
#include "io/stage_inputs.hpp"
#include "rheology/error_propagation.hpp"
#include "rheology/local_rheology.hpp"
#include "rheology/region_of_interest.hpp"

namespace {

using json = nlohmann::json;

const char* const kUsage =
    "transform FIELDS.manifest.json --out RHEOLOGY.h5 [--roi-base D] [--roi-surface D]\n"
    "\n"
    "Computes every derived quantity of the paper (flow type psi, shear rate, pressure\n"
    "components, mu, I, eta, eta_bar, eta_hat, N1, N2, scaled pressures and fluctuations,\n"
    "alpha, ...) in the local frame of the flow at each point of the z-averaged fields,\n"
    "with standard errors by the jackknife over the leave-one-run-out replicas.\n"
    "The fields manifest is verified (sha256) and its .h5 output is read.\n"
    "\n"
    "The free surface is where the x-averaged phi falls to half its bulk value (if the grid\n"
    "ends below it: the fields' flow/free_surface_mean, with a warning); the region\n"
    "of interest keeps base + D_base < y < free surface - D_surface.\n"
    "\n"
    "Writes RHEOLOGY.h5, RHEOLOGY.dat (gnuplot table: x y roi Q Q_se ..., blank line\n"
    "between rows of constant y) and RHEOLOGY.manifest.json, each via a .tmp renamed\n"
    "when complete.\n"
    "\n"
    "Options:\n"
    "  --out PATH          output rheology file (.h5)\n"
    "  --roi-base D        clearance above the base (default 5, both systems)\n"
    "  --roi-surface D     clearance below the free surface (default 9 bin, 6 incline)\n"
    "  --help              this text\n";

// A clearance option in particle diameters: a finite number >= 0.
double clearanceOption(const io::CommandLine& cli, const std::string& option, double fallback) {
  if (!cli.has(option)) return fallback;
  const std::string text = cli.get(option);
  double value = -1.0;
  try {
    value = io::parseNumber(text, option);
  } catch (const std::exception&) {
  }
  if (!(value >= 0.0))
    throw std::runtime_error(option + " = \"" + text + "\": must be a finite number >= 0 (particle diameters)");
  return value;
}

std::string rheologyTable(const std::vector<double>& x, const std::vector<double>& y,
                          const std::vector<std::int64_t>& roi, const rheology::QuantityMaps& q) {
  std::ostringstream out;
  out << "# x y roi";
  for (std::string_view name : rheology::kQuantityNames) out << " " << name << " " << name << "_se";
  out << "\n";
  for (std::size_t j = 0; j < y.size(); ++j) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      const std::size_t p = j * x.size() + i;
      out << io::formatNumber(x[i], 10) << " " << io::formatNumber(y[j], 10) << " " << roi[p];
      for (std::size_t k = 0; k < rheology::kQuantityNames.size(); ++k)
        out << " " << io::formatNumber(q.mean[k][p], 10) << " " << io::formatNumber(q.standard_error[k][p], 10);
      out << "\n";
    }
    out << "\n";
  }
  return out.str();
}

struct FreeSurface {
  double height = 0.0;
  std::string source;
};

// From the fields' phi (region_of_interest.hpp); a grid that ends below the surface
// falls back to the runs' own free-surface height (flow/free_surface_mean), saying so.
FreeSurface freeSurfaceOf(const io::H5Reader& in, const std::string& path, const std::vector<double>& y,
                          const std::vector<double>& phi, std::size_t nx) {
  try {
    return {rheology::locateFreeSurface(y, phi, nx), "phi"};
  } catch (const std::runtime_error& e) {
    if (!in.has("flow/free_surface_mean")) throw;
    const double height = in.readScalar("flow/free_surface_mean");
    if (!std::isfinite(height)) throw;
    std::cerr << "warning: " << e.what() << "; using " << path << "'s flow/free_surface_mean = " << io::formatNumber(height, 10)
              << "\n";
    return {height, "flow/free_surface_mean"};
  }
}

int run(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  io::CommandLine cli(argc, argv, kUsage, {"--out", "--roi-base", "--roi-surface"});
  const std::string out_path = cli.get("--out");
  if (cli.positional().size() != 1)
    throw std::runtime_error("fields manifests = " + std::to_string(cli.positional().size()) +
                             " given, need exactly 1");
  const std::string fields_manifest_path = cli.positional().front();
  const io::Manifest fields_manifest = io::readVerifiedManifest(fields_manifest_path);
  const std::string fields_path = io::outputEndingIn(fields_manifest, ".h5", fields_manifest_path);

  if (!fields_manifest.extra.contains("steady") || !fields_manifest.extra["steady"].is_boolean())
    throw std::runtime_error(fields_manifest_path + " has no extra.steady label (made by an older coarse-grain?)");
  const bool steady = fields_manifest.extra["steady"].get<bool>();
  const io::H5Reader in(fields_path);
  const std::string system_name = in.readString("system");
  const rheology::FlowSystem system = rheology::parseFlowSystem(system_name);
  const rheology::RegionOfInterestSettings defaults = rheology::defaultRegionOfInterest(system);
  const rheology::RegionOfInterestSettings roi_settings{
      clearanceOption(cli, "--roi-base", defaults.base_clearance),
      clearanceOption(cli, "--roi-surface", defaults.surface_clearance)};
  const rheology::MaterialConstants constants;  // d = rho = 1: the units (doc/DESIGN.md Sec. 2)

  const double base_height = in.readScalar("base_height");
  const double runs_value = in.readScalar("num_runs");
  if (!(runs_value >= 2.0) || runs_value != std::floor(runs_value))
    throw std::runtime_error(fields_path + ": num_runs = " + io::formatNumber(runs_value, 10) + ", must be an integer >= 2");
  const auto runs = static_cast<std::size_t>(runs_value);
  const std::vector<double> x = in.readDoubles("grid/x");
  const std::vector<double> y = in.readDoubles("grid/y");
  const io::EnsembleFieldMaps fields = io::readEnsembleFieldMaps(in, fields_path, y.size(), x.size(), runs);

  const rheology::QuantityMaps quantities =
      rheology::propagateJackknifeErrors(fields.mean, fields.replicas, constants);
  const FreeSurface surface = freeSurfaceOf(in, fields_path, y, fields.mean.solid_fraction, x.size());
  const double free_surface = surface.height;
  const std::vector<std::int64_t> roi =
      rheology::regionOfInterestMask(y, x.size(), base_height, free_surface, roi_settings);

  const json transform_config = {{"roi_base_clearance", roi_settings.base_clearance},
                                 {"roi_surface_clearance", roi_settings.surface_clearance},
                                 {"particle_diameter", constants.particle_diameter},
                                 {"particle_density", constants.particle_density}};
  const std::string tmp = io::temporaryPath(out_path);
  {
    io::H5Writer out(tmp);
    out.writeString("system", system_name);
    out.writeString("config", in.readString("config"));
    out.writeString("transform_config", transform_config.dump());
    out.writeScalar("free_surface", free_surface);
    out.writeString("free_surface_source", surface.source);
    out.writeScalar("base_height", base_height);
    out.writeScalar("num_runs", static_cast<double>(runs));
    out.writeScalar("steady", steady ? 1.0 : 0.0);
    out.writeDoubles("grid/x", x, {x.size()});
    out.writeDoubles("grid/y", y, {y.size()});
    out.writeInts("roi", roi, {y.size(), x.size()});
    for (std::size_t q = 0; q < rheology::kQuantityNames.size(); ++q) {
      const std::string name(rheology::kQuantityNames[q]);
      out.writeDoubles("mean/" + name, quantities.mean[q], {y.size(), x.size()});
      out.writeDoubles("stderr/" + name, quantities.standard_error[q], {y.size(), x.size()});
    }
    out.close();
  }
  io::commitFile(tmp, out_path);
  const std::string table_path = io::pathStem(out_path) + ".dat";
  io::writeTextAtomically(table_path, rheologyTable(x, y, roi, quantities));

  io::Manifest result;
  result.stage = "transform";
  result.config = {{"system", system_name}, {"case", fields_manifest.config}, {"transform", transform_config}};
  result.inputs = {io::recordFile(fields_manifest_path), io::recordFile(fields_path)};
  result.outputs = {io::recordFile(out_path), io::recordFile(table_path)};
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::int64_t roi_points = 0;
  for (std::int64_t v : roi) roi_points += v;
  result.extra = {{"num_runs", runs},
                  {"steady", steady},
                  {"free_surface", free_surface},
                  {"free_surface_source", surface.source},
                  {"roi_points", roi_points}};
  io::writeManifest(io::manifestPathBeside(out_path), result);
  std::cout << "transform: " << fields_path << " (" << runs << " runs) -> " << out_path << ", free surface "
            << io::formatNumber(free_surface, 10) << ", " << roi_points << " points in the region of interest\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return io::runReportingErrors(argc, argv, run); }
