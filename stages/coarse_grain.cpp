// coarse-grain: the run manifests of one case -> FIELDS.h5 + FIELDS.manifest.json
// (doc/DESIGN.md Sec. 1 and 4). Verifies each manifest (sha256), refuses runs of
// different configs (config minus "seed"), reads each run.h5's coarse-graining
// sums into cg::RunSums, merges them with cg::EnsembleBuilder (equal weight per
// run, jackknife errors) and writes the ensemble fields atomically.
#include <algorithm>
#include <chrono>
#include <memory>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "cg/ensemble.hpp"
#include "cg/ensemble_steadiness.hpp"
#include "io/atomic_file.hpp"
#include "io/cli.hpp"
#include "io/ensemble_files.hpp"
#include "io/h5_file.hpp"
#include "io/manifest.hpp"
#include "io/steadiness_json.hpp"

namespace {

using nlohmann::json;

const char* kUsage =
    "coarse-grain RUN.manifest.json... --out FIELDS.h5 [--keep-unsteady]\n"
    "\n"
    "Merges the independent runs of one case into ensemble fields (doc/DESIGN.md Sec. 4): each run's\n"
    "coarse-graining moment sums (cg/moments in its run.h5) are divided by its number of\n"
    "samples, runs get equal weight, the fields (number density, phi, v, grad v, div v, the\n"
    "Artoni-Richard fluctuation tensor, collisional, streaming and total stress) are computed\n"
    "from the mean moments, and standard errors come from the delete-one-run jackknife.\n"
    "x-y fields are averaged over the periodic z; fields3d/ holds the 3D mean velocity and phi.\n"
    "Also merges the n(y) profile, the mass flow rate and the free-surface height.\n"
    "\n"
    "Each manifest is verified (an output whose sha256 differs is refused), all runs must share\n"
    "one config apart from \"seed\", and at least 2 runs are needed. The run file is the\n"
    "manifest output ending in .h5.\n"
    "\n"
    "Steadiness (doc/DESIGN.md Sec. 9): a member branched from a spin-up is admitted when its spin-up was\n"
    "steady, a member from rest when its own window was (simulate's verdicts, extra.steadiness).\n"
    "The case is steady when every member is admitted and the members' mean drift rate of each\n"
    "series (kinetic energy, mean speed, bin discharge) is within the spin-up's limit beyond\n"
    "significance x its standard error from the members' scatter (cg/ensemble_steadiness.hpp).\n"
    "A case that is not steady is refused unless --keep-unsteady is given; then it is labelled\n"
    "not steady (scalar \"steady\" = 0 in FIELDS.h5, extra.steady = false in the manifest) and\n"
    "every later stage says so.\n"
    "\n"
    "Writes FIELDS.h5 (via FIELDS.h5.tmp, renamed when complete) and FIELDS.manifest.json.\n"
    "\n"
    "Options:\n"
    "  --out PATH   output fields file (.h5)\n"
    "  --keep-unsteady  keep a case that is not steady, and label it so\n"
    "  --help       this text\n";

json caseConfig(json config) {
  if (config.is_object()) config.erase("seed");
  return config;
}

int run(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  io::CommandLine cli(argc, argv, kUsage, {"--out"}, {"--keep-unsteady"});
  const bool keep_unsteady = cli.has("--keep-unsteady");
  const std::string out_path = cli.get("--out");
  const std::vector<std::string>& manifests = cli.positional();
  if (manifests.size() < 2)
    throw std::runtime_error("runs = " + std::to_string(manifests.size()) +
                             " run manifests given, need >= 2 for a standard error");

  io::Manifest result;
  result.stage = "coarse-grain";
  json run_paths = json::array();
  std::string system;
  double base_height = 0.0;
  std::unique_ptr<cg::EnsembleBuilder> builder;
  std::unique_ptr<cg::BoxGrid> grid;
  std::vector<double> kinetic_energy_drift, mean_speed_drift;  // per run, across its window
  std::vector<double> steady_runs, own_window_steady_runs;       // 1: admitted / own window steady
  std::vector<std::vector<cg::MemberSeriesDrift>> member_drifts;
  dem::SteadyConfig criterion;
  json unsteady_members = json::array(), spin_ups = json::array();
  for (const std::string& manifest_path : manifests) {
    const io::Manifest m = io::readVerifiedManifest(manifest_path);
    const json config = caseConfig(m.config);
    const std::string run_path = io::outputEndingIn(m, ".h5", manifest_path);
    const io::MemberSteadiness member = io::readMemberSteadiness(m, manifest_path);
    if (!member.admitted && !keep_unsteady)
      throw std::runtime_error("member " + manifest_path + " is not steady (" + m.extra["steadiness"].dump() +
                               "): rerun it longer, or give --keep-unsteady to keep it labelled not steady");
    if (!member.admitted) unsteady_members.push_back(manifest_path);
    steady_runs.push_back(member.admitted ? 1.0 : 0.0);
    own_window_steady_runs.push_back(member.own_window_steady ? 1.0 : 0.0);
    member_drifts.push_back(member.drifts);
    criterion = member.criterion;
    if (m.extra.contains("branched_from") && m.extra["branched_from"].is_string() &&
        std::find(spin_ups.begin(), spin_ups.end(), m.extra["branched_from"]) == spin_ups.end())
      spin_ups.push_back(m.extra["branched_from"]);
    io::H5Reader run(run_path);
    const std::string run_system = run.readString("system");
    const cg::BoxGrid run_grid = io::runGrid(run, run_path);
    if (!builder) {
      result.config = config;
      system = run_system;
      base_height = io::runBaseHeight(run, system, config, run_path);
      grid = std::make_unique<cg::BoxGrid>(run_grid);
      builder = std::make_unique<cg::EnsembleBuilder>(run_grid);
    } else if (config != result.config) {
      throw std::runtime_error("manifest " + manifest_path + " has another config (minus seed) than " +
                               manifests.front() + ": runs of one case must share it");
    } else if (run_system != system || !io::sameGrid(run_grid, *grid)) {
      throw std::runtime_error(run_path + ": system or coarse-graining grid differs from " +
                               manifests.front() + "'s run");
    }
    builder->addRun(io::readRunSums(run, *grid, run_path));
    kinetic_energy_drift.push_back(member.kinetic_energy_drift);
    mean_speed_drift.push_back(member.mean_speed_drift);
    run_paths.push_back(run_path);
    result.inputs.push_back(io::recordFile(run_path));
    result.inputs.push_back(io::recordFile(manifest_path));
  }
  const cg::EnsembleVerdict ensemble = cg::assessEnsembleSteadiness(member_drifts, criterion);
  const json ensemble_json = io::toJson(ensemble, criterion);
  if (!ensemble.steady && !keep_unsteady)
    throw std::runtime_error("the members' drifts together are not steady (" + ensemble_json.dump() +
                             "): run the spin-up longer, or give --keep-unsteady to keep the case labelled");
  const bool steady = unsteady_members.empty() && ensemble.steady;
  const cg::CaseFields merged = builder->finish();
  const cg::BoxGrid flat = grid->zAveraged();

  const std::string tmp = io::temporaryPath(out_path);
  {
    io::H5Writer out(tmp);
    out.writeString("system", system);
    out.writeString("config", result.config.dump());
    out.writeString("runs", run_paths.dump());
    out.writeScalar("base_height", base_height);
    out.writeScalar("num_runs", static_cast<double>(merged.runs));
    out.writeDoubles("grid/x", io::centres(flat.x()), {flat.x().count});
    out.writeDoubles("grid/y", io::centres(flat.y()), {flat.y().count});
    out.writeDoubles("grid/z", io::centres(grid->z()), {grid->z().count});
    for (const cg::EnsembleField& f : merged.fields) io::writeEnsembleField(out, f, f.name, merged.runs);
    const io::Shape cube = {grid->z().count, grid->y().count, grid->x().count};
    out.writeDoubles("fields3d/velocity", merged.fields3d.velocity, {cube[0], cube[1], cube[2], 3});
    out.writeDoubles("fields3d/phi", merged.fields3d.phi, cube);
    const std::size_t nb = merged.profile_y.size();
    out.writeDoubles("profile/y", merged.profile_y, {nb});
    out.writeDoubles("profile/number_density_mean", merged.number_density_profile.mean, {nb});
    out.writeDoubles("profile/number_density_stderr", merged.number_density_profile.standard_error,
                     {nb});
    out.writeDoubles("profile/number_density_jackknife", merged.number_density_profile.replicas,
                     {merged.runs, nb});
    out.writeScalar("flow/mass_rate_mean", merged.mass_rate.mean[0]);
    out.writeScalar("flow/mass_rate_stderr", merged.mass_rate.standard_error[0]);
    out.writeDoubles("flow/mass_rate_runs", merged.mass_rate_runs, {merged.runs});
    out.writeScalar("flow/free_surface_mean", merged.free_surface_mean);
    out.writeDoubles("flow/kinetic_energy_drift_runs", kinetic_energy_drift, {merged.runs});
    out.writeDoubles("flow/mean_speed_drift_runs", mean_speed_drift, {merged.runs});
    out.writeDoubles("flow/steady_runs", steady_runs, {merged.runs});
    out.writeDoubles("flow/own_window_steady_runs", own_window_steady_runs, {merged.runs});
    out.writeString("flow/ensemble_steadiness", ensemble_json.dump());
    out.writeScalar("steady", steady ? 1.0 : 0.0);
    out.close();
  }
  io::commitFile(tmp, out_path);

  result.outputs.push_back(io::recordFile(out_path));
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.extra = {{"num_runs", merged.runs},
                  {"mass_rate_mean", merged.mass_rate.mean[0]},
                  {"mass_rate_stderr", merged.mass_rate.standard_error[0]},
                  {"kinetic_energy_drift_runs", kinetic_energy_drift},
                  {"mean_speed_drift_runs", mean_speed_drift},
                  {"steady", steady},
                  {"unsteady_members", unsteady_members},
                  {"ensemble_steadiness", ensemble_json},
                  {"spin_ups", spin_ups}};
  if (!unsteady_members.empty())
    std::cerr << "warning: " << out_path << " keeps " << unsteady_members.size() << " of " << merged.runs
              << " members that are not steady; the case is labelled not steady\n";
  if (!ensemble.steady)
    std::cerr << "warning: " << out_path << ": the members' drifts together are not steady; the case is "
              << "labelled not steady\n";
  io::writeManifest(io::manifestPathBeside(out_path), result);
  std::cout << "coarse-grain: " << merged.runs << " runs -> " << out_path << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return io::runReportingErrors(argc, argv, run); }
