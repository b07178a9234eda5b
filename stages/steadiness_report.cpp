// steadiness-report: fields manifests -> the steadiness table (text and LaTeX), the
// windows of each case and the time series of its approach from rest (doc/DESIGN.md Sec. 9).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/cli.hpp"
#include "io/h5_file.hpp"
#include "io/manifest.hpp"
#include "io/run_file.hpp"
#include "io/stage_inputs.hpp"
#include "plot/steadiness_table.hpp"

namespace {

using nlohmann::json;

const char* kUsage = R"(steadiness-report: how steady each case is, from its manifests.

usage: steadiness-report FIELDS.manifest.json... --text T.txt --latex T.tex --windows W.dat --series S.dat

Per case (a coarse-grain manifest): when its spin-up became steady, or that it did not
within its cap (the spin-up's manifest, extra.steadiness); where each member has a fill
of its own, the range over the fills, or how many were not steady; how many members coarse-grain
admitted, how many of their own windows judged alone are steady (a diagnostic: a member's
window is too short to judge itself), their largest kinetic-energy and mean-speed drifts,
the members' mean drift rate of each series with its standard error (% per 100 time
units; "!" beyond the limit), and coarse-grain's verdict on the case. --series writes,
per case (one gnuplot index each, in the order given), t, kinetic energy per particle
and mean speed from rest: the series of the first member's spin-up,
or the first member's when the members started from rest (PROTOCOL=literal);
--windows writes each case's spin-up time and sampling window.)";

double largestMagnitude(const std::vector<double>& v) {
  double worst = 0.0;
  for (double d : v) worst = std::isnan(d) || std::isnan(worst) ? std::nan("") : std::max(worst, std::fabs(d));
  return worst;
}

struct Case {
  plot::CaseSteadiness steadiness;
  std::string series_run;  // the run file whose series starts from rest
};

Case readCase(const std::string& fields_manifest_path) {
  const io::Manifest fields = io::readVerifiedManifest(fields_manifest_path);
  const io::H5Reader file(io::outputEndingIn(fields, ".h5", fields_manifest_path));
  Case c;
  plot::CaseSteadiness& s = c.steadiness;
  s.name = io::caseName(fields_manifest_path);
  const std::vector<double> admitted = file.readDoubles("flow/steady_runs");
  const std::vector<double> own_window = file.readDoubles("flow/own_window_steady_runs");
  s.members = admitted.size();
  for (double v : admitted) s.admitted_members += v > 0.5 ? 1 : 0;
  for (double v : own_window) s.own_window_steady_members += v > 0.5 ? 1 : 0;
  s.steady = file.readScalar("steady") > 0.5;
  const json ensemble = json::parse(file.readString("flow/ensemble_steadiness"));
  for (const auto& [name, v] : ensemble.at("series").items())
    s.ensemble.push_back({name, v.value("mean_drift_rate", std::nan("")), v.value("mean_drift_rate_se", std::nan("")),
                          v.at("steady").get<bool>()});
  s.max_kinetic_energy_drift = largestMagnitude(file.readDoubles("flow/kinetic_energy_drift_runs"));
  s.max_mean_speed_drift = largestMagnitude(file.readDoubles("flow/mean_speed_drift_runs"));
  const json runs = json::parse(file.readString("runs"));
  const io::Manifest first = io::readVerifiedManifest(io::manifestPathBeside(runs.at(0).get<std::string>()));
  s.window_start = first.extra.at("window")[0].get<double>();
  s.window_end = first.extra.at("window")[1].get<double>();
  c.series_run = runs.at(0).get<std::string>();
  // Each spin-up once, in the order of the members that branched from it (coarse-grain
  // records them); it ended where its final state stands.
  for (const json& spin_up : fields.extra.at("spin_ups")) {
    const std::string path = spin_up.get<std::string>();
    const io::Manifest spin = io::readVerifiedManifest(io::manifestPathBeside(path));
    const json& v = spin.extra.at("steadiness");
    s.spin_ups.push_back({v.at("steady").get<bool>(), v.at("steady_time").is_number() ? v["steady_time"].get<double>() : -1.0,
                          io::H5Reader(path).readScalar("final/time")});
    if (s.spin_ups.size() == 1) c.series_run = path;
  }
  return c;
}

std::string seriesBlocks(const std::vector<Case>& cases) {
  std::ostringstream s;
  s << std::setprecision(8);
  for (const Case& c : cases) {
    const io::H5Reader run(c.series_run);
    const cg::TimeSeries t = io::readTimeSeries(run);
    const double mobile = json::parse(run.readString("config")).at("particles").at("count").get<double>();
    s << "# " << c.steadiness.name << " (" << c.series_run << "): t kinetic_energy_per_particle mean_speed\n";
    for (std::size_t k = 0; k < t.time.size(); ++k)
      s << t.time[k] << " " << t.kinetic_energy[k] / mobile << " " << t.mean_speed[k] << "\n";
    s << "\n\n";
  }
  return s.str();
}

}  // namespace

int run(int argc, char** argv) {
  io::CommandLine cli(argc, argv, kUsage, {"--text", "--latex", "--windows", "--series"});
  if (cli.positional().empty()) cli.fail("give at least one fields manifest");
  std::vector<Case> cases;
  std::vector<plot::CaseSteadiness> rows;
  for (const std::string& path : cli.positional()) {
    cases.push_back(readCase(path));
    rows.push_back(cases.back().steadiness);
  }
  io::writeTextAtomically(cli.get("--text"), plot::steadinessText(rows));
  io::writeTextAtomically(cli.get("--latex"), plot::steadinessLatex(rows));
  io::writeTextAtomically(cli.get("--windows"), plot::steadinessWindows(rows));
  io::writeTextAtomically(cli.get("--series"), seriesBlocks(cases));
  return 0;
}

int main(int argc, char** argv) { return io::runReportingErrors(argc, argv, run); }
