// plot-data: the pipeline's outputs -> the figures' gnuplot-ready text (doc/DESIGN.md Sec. 8),
// one sub-command per kind of plot data, and verify-manifests. The text is made in
// src/plot (figure_data, streamlines, histogram, flow_type_field); this file wires.
#include <algorithm>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/cli.hpp"
#include "io/h5_file.hpp"
#include "io/fit_points.hpp"
#include "io/manifest.hpp"
#include "io/number_text.hpp"
#include "io/stage_inputs.hpp"
#include "plot/binned_mean.hpp"
#include "plot/figure_data.hpp"
#include "plot/flow_type_field.hpp"
#include "plot/histogram.hpp"
#include "plot/streamlines.hpp"

namespace {

const char* const kUsage =
    "plot-data COMMAND [options]   (plot-data COMMAND --help for each)\n"
    "\n"
    "Turns the pipeline's outputs into gnuplot-ready text. Inputs may be given as a stage\n"
    "manifest (.manifest.json: verified by sha256, its .h5 output read) or as the .h5 itself.\n"
    "Commands:\n"
    "  snapshot          particles of a run's final/ group: x y z speed reinserted fixed (fig1)\n"
    "  map               a rheology.h5 quantity on the x-y grid as 'x y value' blocks (fig2-4)\n"
    "  yz-map            |v| in the y-z plane at x = 0 from fields3d/velocity (fig2b)\n"
    "  streamlines       streamlines of fields.h5 mean velocity, x-y or y-z at x = 0 (fig2)\n"
    "  flow-types        streamlines of v_x = y, v_y = psi x for psi = -1 ... 1 (fig6)\n"
    "  histogram         f(q) of a rheology quantity over the region of interest (fig3, fig4)\n"
    "  roi-table         ROI points of several cases: Q Q_se ... case (scatter figures)\n"
    "  binned-mean       mean and se of a table's y in bins equal in log x (fig7, fig13 trends)\n"
    "  density-profile   n(y) of fields.h5 profile/ (fig8)\n"
    "  verify-manifests  every *.manifest.json under a folder verifies (sha256)\n"
    "(the report's numbers, verify and Table 1 are report-numbers'; the continuum comparison\n"
    "is continuum-compare's; the steadiness table is steadiness-report's)\n";

io::CommandLine parseSub(int argc, char** argv, const std::string& usage, std::set<std::string> valued,
                         std::set<std::string> flags = {}) {
  return io::CommandLine(argc - 1, argv + 1, usage, std::move(valued), std::move(flags));
}

// The one input of a sub-command that takes one, resolved through its manifest.
std::string oneInput(const io::CommandLine& cli, const std::string& what) {
  if (cli.positional().size() != 1) cli.fail("give one " + what + " file");
  return io::resolveH5(cli.positional()[0]);
}

int snapshot(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "plot-data snapshot RUN.h5|RUN.manifest.json --out FILE.dat\n"
      "Writes 'x y z speed reinserted fixed' for every active or fixed particle of final/.", {"--out"});
  io::writeTextAtomically(cli.get("--out"), plot::snapshotText(oneInput(cli, "run")));
  return 0;
}

int map(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "plot-data map RHEOLOGY.h5|.manifest.json --quantity Q --out FILE.dat [--roi-only]\n"
      "Writes 'x y Q' blocks of mean/Q (speed, u, phi, eps, alpha, ...); --roi-only writes NaN\n"
      "outside the region of interest. --roi-vars FILE writes the region's extent as gnuplot\n"
      "variables roi_x_min, roi_x_max, roi_y_min, roi_y_max (box centres +- half a spacing).",
      {"--quantity", "--out", "--roi-vars"}, {"--roi-only"});
  const std::string path = oneInput(cli, "rheology");
  const std::string text = plot::quantityMapText(path, cli.get("--quantity"), cli.has("--roi-only"));
  if (cli.has("--roi-vars")) io::writeTextAtomically(cli.get("--roi-vars"), plot::roiExtentText(path));
  io::writeTextAtomically(cli.get("--out"), text);
  return 0;
}

int yzMap(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "plot-data yz-map FIELDS.h5|.manifest.json --out FILE.dat\n"
      "Writes 'z y |v|' blocks at the grid column nearest x = 0 (fields3d/velocity).", {"--out"});
  io::writeTextAtomically(cli.get("--out"), plot::yzSpeedMapText(oneInput(cli, "fields")));
  return 0;
}

int streamlines(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "plot-data streamlines FIELDS.h5|.manifest.json --out FILE.dat [--plane xy|yz] [--seeds N]\n"
      "                      [--seed-y Y] [--step DS]\n"
      "Streamlines of the mean velocity (xy: v_x, v_y of mean/velocity, periodic in x; yz: v_z,\n"
      "v_y at the column nearest x = 0, periodic in z), seeded on the horizontal line y = Y\n"
      "(default: 3 below flow/free_surface_mean), traced both ways, stopping at empty boxes,\n"
      "the grid edge or |v| < 1e-3 max|v|. Output: 'x y' (or 'z y') blocks.",
      {"--out", "--plane", "--seeds", "--seed-y", "--step"});
  const std::string path = oneInput(cli, "fields");
  const long long seeds = cli.getInteger("--seeds", 15);
  if (seeds < 1) cli.fail("--seeds = " + std::to_string(seeds) + " must be >= 1");
  const double step = cli.has("--step") ? io::parseNumber(cli.get("--step"), "--step") : -1.0;
  if (cli.has("--step") && !(step > 0.0)) cli.fail("--step must be > 0");
  const double seed_y = cli.has("--seed-y") ? io::parseNumber(cli.get("--seed-y"), "--seed-y")
                                            : io::H5Reader(path).readScalar("flow/free_surface_mean") - 3.0;
  const plot::GriddedVelocity field = plot::planeVelocity(path, cli.get("--plane", "xy"));
  io::writeTextAtomically(cli.get("--out"), plot::formatStreamlines(plot::seededStreamlines(
                                                field, seed_y, static_cast<std::size_t>(seeds), step)));
  return 0;
}

int flowTypes(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "plot-data flow-types --out-prefix PREFIX [--psi -1,-0.5,0,0.5,1]\n"
      "Writes PREFIX<psi>.dat: streamlines of v_x = y, v_y = psi x in [-1, 1]^2 (fig6).",
      {"--out-prefix", "--psi"});
  const std::string prefix = cli.get("--out-prefix");
  for (const std::string& text : io::splitList(cli.get("--psi", "-1,-0.5,0,0.5,1"))) {
    const double psi = io::parseNumber(text, "--psi");
    io::writeTextAtomically(prefix + text + ".dat",
                            plot::formatStreamlines(plot::flowTypeStreamlines(psi, plot::FlowTypeView{})));
  }
  return 0;
}

int histogram(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "plot-data histogram RHEOLOGY.h5|.manifest.json --quantity Q --lower A --upper B --bins N --out FILE.dat\n"
      "Writes the normalised distribution f(Q) (integral 1) over the region of interest.",
      {"--quantity", "--lower", "--upper", "--bins", "--out"});
  const std::string path = oneInput(cli, "rheology");
  const io::H5Reader in(path);
  const std::string q = cli.get("--quantity");
  if (!in.has("mean/" + q)) throw std::runtime_error(path + " has no dataset mean/" + q);
  const long long bins = cli.getInteger("--bins");
  if (bins < 1) cli.fail("--bins = " + std::to_string(bins) + " must be >= 1");
  const plot::HistogramRange range{io::parseNumber(cli.get("--lower"), "--lower"),
                                   io::parseNumber(cli.get("--upper"), "--upper"), static_cast<std::size_t>(bins)};
  const plot::Distribution f = plot::normalisedDistribution(in.readDoubles("mean/" + q), in.readInts("roi"), range);
  io::writeTextAtomically(cli.get("--out"), plot::formatDistribution(f, q));
  return 0;
}

int roiTable(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "plot-data roi-table RHEOLOGY.h5|.manifest.json... --quantities Q1,Q2,... --out FILE.dat\n"
      "                    [--filter Q:R]...\n"
      "Writes 'Q1 Q1_se Q2 Q2_se ... case' for every region-of-interest point with finite values,\n"
      "one gnuplot index per case (two blank lines between), case = D_o or theta. --filter\n"
      "keeps points with se(Q)/|Q| < R (the paper's standard-error criterion).",
      {"--quantities", "--out", "--filter"});
  if (cli.positional().empty()) cli.fail("give at least one rheology file");
  std::vector<std::pair<std::string, double>> filters;
  for (const std::string& f : cli.getAll("--filter")) {
    const std::size_t colon = f.find(':');
    if (colon == std::string::npos) cli.fail("--filter = \"" + f + "\": must be Q:R");
    filters.emplace_back(f.substr(0, colon), io::parseNumber(f.substr(colon + 1), "--filter " + f));
  }
  std::vector<std::string> paths;
  for (const std::string& input : cli.positional()) paths.push_back(io::resolveH5(input));
  io::writeTextAtomically(cli.get("--out"), plot::roiTableText(paths, io::splitList(cli.get("--quantities")), filters));
  return 0;
}

int binnedMean(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "plot-data binned-mean TABLE.dat --x-column I --y-column J --out FILE.dat [--bins N] [--min-count M]\n"
      "                      [--names X,Y]\n"
      "Pools every row of a text table (a roi-table output: '#' comments, blank lines) and writes\n"
      "'x_mean y_mean y_se n x_lower x_upper' for N bins (default 12) equal in log x over the\n"
      "table's x range, leaving out bins with fewer than M points (default 3). Columns count from 1;\n"
      "X, Y name them in the header (default x,y).",
      {"--x-column", "--y-column", "--out", "--bins", "--min-count", "--names"});
  if (cli.positional().size() != 1) cli.fail("give one table file");
  const long long x_column = cli.getInteger("--x-column"), y_column = cli.getInteger("--y-column");
  if (x_column < 1 || y_column < 1) cli.fail("--x-column and --y-column count from 1");
  const long long bins = cli.getInteger("--bins", 12), min_count = cli.getInteger("--min-count", 3);
  if (bins < 1) cli.fail("--bins = " + std::to_string(bins) + " must be >= 1");
  if (min_count < 2) cli.fail("--min-count = " + std::to_string(min_count) + " must be >= 2");
  const std::vector<std::vector<double>> rows =
      io::numericRows(cli.positional()[0], static_cast<std::size_t>(std::max(x_column, y_column)));
  std::vector<double> x, y;
  for (const std::vector<double>& r : rows) {
    x.push_back(r[static_cast<std::size_t>(x_column - 1)]);
    y.push_back(r[static_cast<std::size_t>(y_column - 1)]);
  }
  const std::vector<std::string> names = io::splitList(cli.get("--names", "x,y"));
  if (names.size() != 2) cli.fail("--names = \"" + cli.get("--names") + "\": must be X,Y");
  io::writeTextAtomically(cli.get("--out"),
                          plot::formatBinnedMeans(plot::binnedMeansLogX(x, y, static_cast<std::size_t>(bins),
                                                                        static_cast<std::size_t>(min_count)),
                                                  names[0], names[1]));
  return 0;
}

int densityProfile(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "plot-data density-profile FIELDS.h5|.manifest.json --out FILE.dat\n"
      "Writes 'y n n_se' with y the height above the base (profile/ of the fields file).", {"--out"});
  io::writeTextAtomically(cli.get("--out"), plot::densityProfileText(oneInput(cli, "fields")));
  return 0;
}

int verifyManifests(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "plot-data verify-manifests DIR\n"
      "Reads every *.manifest.json under DIR and checks each output's sha256; prints one line\n"
      "per manifest and exits 1 if any fails or none is found.", {});
  if (cli.positional().size() != 1) cli.fail("give one folder");
  const std::string dir = cli.positional()[0];
  if (!std::filesystem::is_directory(dir)) throw std::runtime_error("folder " + dir + " does not exist");
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && io::endsWith(entry.path().string(), ".manifest.json"))
      paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  std::size_t failed = 0;
  for (const std::string& p : paths) {
    try {
      const io::Manifest m = io::readVerifiedManifest(p);
      std::cout << "ok      " << p << " (" << m.outputs.size() << " outputs)\n";
    } catch (const std::exception& e) {
      ++failed;
      std::cout << "FAILED  " << p << ": " << e.what() << "\n";
    }
  }
  std::cout << paths.size() - failed << " of " << paths.size() << " manifests verify\n";
  return failed == 0 && !paths.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::map<std::string, std::function<int(int, char**)>> commands = {
      {"snapshot", snapshot},       {"map", map},           {"yz-map", yzMap},
      {"streamlines", streamlines}, {"flow-types", flowTypes}, {"histogram", histogram},
      {"roi-table", roiTable},      {"binned-mean", binnedMean}, {"density-profile", densityProfile}, {"verify-manifests", verifyManifests}};
  return io::runSubCommand("plot-data", kUsage, commands, argc, argv);
}
