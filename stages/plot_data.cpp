// plot-data: the pipeline's outputs -> gnuplot-ready text, the report's numbers and
// `make verify` (DESIGN Sec. 1 "plot", Sec. 7 and 8). One sub-command per kind of plot
// data; the geometry (streamlines, histograms, the published comparison) is in
// src/plot, this file reads HDF5/JSON, calls it and writes text atomically.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/cli.hpp"
#include "io/h5_file.hpp"
#include "io/manifest.hpp"
#include "plot/field_comparison.hpp"
#include "plot/flow_type_field.hpp"
#include "plot/histogram.hpp"
#include "plot/model_parameters.hpp"
#include "plot/published_comparison.hpp"
#include "plot/streamlines.hpp"

namespace {

using json = nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* const kUsage =
    "plot-data COMMAND [options]   (plot-data COMMAND --help for each)\n"
    "\n"
    "Turns the pipeline's outputs into gnuplot-ready text, the report's macro file and the\n"
    "verify table. Inputs may be given as a stage manifest (.manifest.json: verified by\n"
    "sha256, its .h5 output read) or as the .h5 itself. Commands:\n"
    "  snapshot          particles of a run's final/ group: x y z speed reinserted fixed (fig1)\n"
    "  map               a rheology.h5 quantity on the x-y grid as 'x y value' blocks (fig2-4)\n"
    "  yz-map            |v| in the y-z plane at x = 0 from fields3d/velocity (fig2b)\n"
    "  streamlines       streamlines of fields.h5 mean velocity, x-y or y-z at x = 0 (fig2)\n"
    "  flow-types        streamlines of v_x = y, v_y = psi x for psi = -1 ... 1 (fig6)\n"
    "  histogram         f(q) of a rheology quantity over the region of interest (fig3, fig4)\n"
    "  roi-table         ROI points of several cases: Q Q_se ... case (scatter figures)\n"
    "  density-profile   n(y) of fields.h5 profile/ (fig8)\n"
    "  phi-table         Table 1: phi = phi_m - r I^s fit parameters (LaTeX + text)\n"
    "  macros            the report's \\newcommand file and a gnuplot variable file\n"
    "  verify            reproduced against published numbers: text + LaTeX table\n"
    "  verify-manifests  every *.manifest.json under a folder verifies (sha256)\n"
    "  continuum-compare the continuum solution beside the DEM: maps, profiles, mass rates\n"
    "(the steadiness table is steadiness-report's)\n";

// ---- small helpers ------------------------------------------------------------------

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A manifest is verified and its first .h5 output returned; an .h5 is returned as is.
std::string resolveH5(const std::string& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error("input " + path + " does not exist");
  if (!endsWith(path, ".manifest.json")) return path;
  const io::Manifest m = io::readVerifiedManifest(path);
  for (const io::FileRecord& f : m.outputs)
    if (endsWith(f.path, ".h5")) return f.path;
  throw std::runtime_error("manifest " + path + " lists no .h5 output");
}

// A manifest is verified and its first .json output (not a manifest) returned.
std::string resolveJson(const std::string& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error("input " + path + " does not exist");
  if (!endsWith(path, ".manifest.json")) return path;
  const io::Manifest m = io::readVerifiedManifest(path);
  for (const io::FileRecord& f : m.outputs)
    if (endsWith(f.path, ".json") && !endsWith(f.path, ".manifest.json")) return f.path;
  throw std::runtime_error("manifest " + path + " lists no .json output");
}

json readJsonFile(const std::string& path) {
  try {
    return json::parse(io::readText(path));
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": not valid JSON (" + e.what() + ")");
  }
}

double numberOrNaN(const json& j) { return j.is_number() ? j.get<double>() : kNaN; }

// j at a dotted path ("fits.jop.params.mu_s.value"), or null if any key is missing.
json at(const json& j, const std::string& dotted) {
  const json* node = &j;
  std::istringstream keys(dotted);
  std::string key;
  while (std::getline(keys, key, '.')) {
    if (!node->is_object() || !node->contains(key)) return nullptr;
    node = &node->at(key);
  }
  return *node;
}

double parseNumber(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double value = kNaN;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(value))
    throw std::runtime_error(option + " = \"" + text + "\": must be a finite number");
  return value;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

std::string fmt(double x, int digits = 8) {
  if (!std::isfinite(x)) return "NaN";
  std::ostringstream s;
  s << std::setprecision(digits) << x;
  return s.str();
}

io::CommandLine parseSub(int argc, char** argv, const std::string& usage, std::set<std::string> valued,
                         std::set<std::string> flags = {}) {
  return io::CommandLine(argc - 1, argv + 1, usage, std::move(valued), std::move(flags));
}

// The control value of a case: D_o (bin) or theta (incline), from the config attribute.
double caseControl(const io::H5Reader& in) {
  const json config = json::parse(in.readString("config"));
  if (in.readString("system") == "bin") return config.at("bin").at("outlet_width").get<double>();
  return config.at("incline").at("angle_deg").get<double>();
}

struct Grid2 {
  std::vector<double> x, y;
};

Grid2 readGrid(const io::H5Reader& in) { return {in.readDoubles("grid/x"), in.readDoubles("grid/y")}; }

// "x y value" rows, blocks of constant y separated by blank lines (gnuplot image/pm3d).
std::string formatMap(const std::vector<double>& xs, const std::vector<double>& ys, const std::vector<double>& values,
                      const std::string& header) {
  std::ostringstream text;
  text << "# " << header << "\n";
  for (std::size_t j = 0; j < ys.size(); ++j) {
    for (std::size_t i = 0; i < xs.size(); ++i)
      text << fmt(xs[i]) << " " << fmt(ys[j]) << " " << fmt(values[j * xs.size() + i]) << "\n";
    text << "\n";
  }
  return text.str();
}

double uniformSpacing(const std::vector<double>& centres, const std::string& what) {
  if (centres.size() < 2) throw std::runtime_error(what + " has " + std::to_string(centres.size()) + " points: need >= 2");
  return centres[1] - centres[0];
}

// ---- snapshot -------------------------------------------------------------------------

int snapshot(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "plot-data snapshot RUN.h5|RUN.manifest.json --out FILE.dat\n"
      "Writes 'x y z speed reinserted fixed' for every active or fixed particle of final/.", {"--out"});
  if (cli.positional().size() != 1) cli.fail("give one run file");
  const std::string path = resolveH5(cli.positional()[0]);
  const io::H5Reader in(path);
  const std::vector<double> r = in.readDoubles("final/position"), v = in.readDoubles("final/velocity");
  const std::vector<std::int64_t> reinserted = in.readInts("final/reinserted"), active = in.readInts("final/active"),
                                  fixed = in.readInts("final/fixed");
  const std::size_t n = active.size();
  if (r.size() != 3 * n || v.size() != 3 * n || reinserted.size() != n || fixed.size() != n)
    throw std::runtime_error(path + ": final/ arrays disagree in length");
  std::ostringstream text;
  text << "# x y z speed reinserted fixed  (" << in.readString("system") << ", t = " << fmt(in.readScalar("final/time"))
       << ")\n";
  for (std::size_t k = 0; k < n; ++k) {
    if (!active[k] && !fixed[k]) continue;
    const double speed = std::sqrt(v[3 * k] * v[3 * k] + v[3 * k + 1] * v[3 * k + 1] + v[3 * k + 2] * v[3 * k + 2]);
    text << fmt(r[3 * k], 6) << " " << fmt(r[3 * k + 1], 6) << " " << fmt(r[3 * k + 2], 6) << " " << fmt(speed, 6)
         << " " << reinserted[k] << " " << fixed[k] << "\n";
  }
  io::writeTextAtomically(cli.get("--out"), text.str());
  return 0;
}

// ---- maps -------------------------------------------------------------------------------

int map(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "plot-data map RHEOLOGY.h5|.manifest.json --quantity Q --out FILE.dat [--roi-only]\n"
      "Writes 'x y Q' blocks of mean/Q (speed, u, phi, eps, alpha, ...); --roi-only writes NaN\n"
      "outside the region of interest. --roi-vars FILE writes the region's extent as gnuplot\n"
      "variables roi_x_min, roi_x_max, roi_y_min, roi_y_max (box centres +- half a spacing).",
      {"--quantity", "--out", "--roi-vars"}, {"--roi-only"});
  if (cli.positional().size() != 1) cli.fail("give one rheology file");
  const std::string path = resolveH5(cli.positional()[0]);
  const io::H5Reader in(path);
  const std::string q = cli.get("--quantity");
  if (!in.has("mean/" + q)) throw std::runtime_error(path + " has no dataset mean/" + q);
  std::vector<double> values = in.readDoubles("mean/" + q);
  const Grid2 g = readGrid(in);
  if (values.size() != g.x.size() * g.y.size()) throw std::runtime_error(path + ": mean/" + q + " is not [ny, nx]");
  if (cli.has("--roi-only")) {
    const std::vector<std::int64_t> roi = in.readInts("roi");
    for (std::size_t k = 0; k < values.size(); ++k)
      if (roi[k] != 1) values[k] = kNaN;
  }
  if (cli.has("--roi-vars")) {
    const std::vector<std::int64_t> roi = in.readInts("roi");
    double x_min = kNaN, x_max = kNaN, y_min = kNaN, y_max = kNaN;
    for (std::size_t j = 0; j < g.y.size(); ++j)
      for (std::size_t i = 0; i < g.x.size(); ++i) {
        if (roi[j * g.x.size() + i] != 1) continue;
        x_min = std::isnan(x_min) ? g.x[i] : std::min(x_min, g.x[i]);
        x_max = std::isnan(x_max) ? g.x[i] : std::max(x_max, g.x[i]);
        y_min = std::isnan(y_min) ? g.y[j] : std::min(y_min, g.y[j]);
        y_max = std::isnan(y_max) ? g.y[j] : std::max(y_max, g.y[j]);
      }
    const double hx = 0.5 * uniformSpacing(g.x, "grid/x"), hy = 0.5 * uniformSpacing(g.y, "grid/y");
    io::writeTextAtomically(cli.get("--roi-vars"),
                            "# region of interest of " + path + "\nroi_x_min = " + fmt(x_min - hx) + "\nroi_x_max = " +
                                fmt(x_max + hx) + "\nroi_y_min = " + fmt(y_min - hy) + "\nroi_y_max = " + fmt(y_max + hy) +
                                "\nfree_surface = " + fmt(in.readScalar("free_surface")) + "\n");
  }
  io::writeTextAtomically(cli.get("--out"), formatMap(g.x, g.y, values, "x y " + q + "  (" + path + ")"));
  return 0;
}

// The x index nearest x = 0 of a fields file.
std::size_t columnNearestZero(const std::vector<double>& xs) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < xs.size(); ++i)
    if (std::fabs(xs[i]) < std::fabs(xs[best])) best = i;
  return best;
}

struct YzVelocity {
  std::vector<double> z, y, v_x, v_y, v_z;  // [ny, nz] at the column nearest x = 0
  double x = 0.0;
};

YzVelocity readYzVelocity(const std::string& path) {
  const io::H5Reader in(path);
  io::Shape shape;
  const std::vector<double> v = in.readDoubles("fields3d/velocity", &shape);
  if (shape.size() != 4 || shape[3] != 3) throw std::runtime_error(path + ": fields3d/velocity is not [nz, ny, nx, 3]");
  const std::vector<double> xs = in.readDoubles("grid/x");
  YzVelocity f;
  f.z = in.readDoubles("grid/z");
  f.y = in.readDoubles("grid/y");
  const std::size_t nz = shape[0], ny = shape[1], nx = shape[2];
  if (xs.size() != nx || f.z.size() != nz || f.y.size() != ny)
    throw std::runtime_error(path + ": grid/x, y, z disagree with fields3d/velocity");
  const std::size_t i = columnNearestZero(xs);
  f.x = xs[i];
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t k = 0; k < nz; ++k) {
      const std::size_t base = ((k * ny + j) * nx + i) * 3;
      f.v_x.push_back(v[base]);
      f.v_y.push_back(v[base + 1]);
      f.v_z.push_back(v[base + 2]);
    }
  return f;
}

int yzMap(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "plot-data yz-map FIELDS.h5|.manifest.json --out FILE.dat\n"
      "Writes 'z y |v|' blocks at the grid column nearest x = 0 (fields3d/velocity).", {"--out"});
  if (cli.positional().size() != 1) cli.fail("give one fields file");
  const std::string path = resolveH5(cli.positional()[0]);
  const YzVelocity f = readYzVelocity(path);
  std::vector<double> speed;
  for (std::size_t k = 0; k < f.v_x.size(); ++k)
    speed.push_back(std::sqrt(f.v_x[k] * f.v_x[k] + f.v_y[k] * f.v_y[k] + f.v_z[k] * f.v_z[k]));
  io::writeTextAtomically(cli.get("--out"), formatMap(f.z, f.y, speed, "z y |v| at x = " + fmt(f.x)));
  return 0;
}

// ---- streamlines -----------------------------------------------------------------------

int streamlines(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "plot-data streamlines FIELDS.h5|.manifest.json --out FILE.dat [--plane xy|yz] [--seeds N]\n"
      "                      [--seed-y Y] [--step DS]\n"
      "Streamlines of the mean velocity (xy: v_x, v_y of mean/velocity, periodic in x; yz: v_z,\n"
      "v_y at the column nearest x = 0, periodic in z), seeded on the horizontal line y = Y\n"
      "(default: 3 below flow/free_surface_mean), traced both ways, stopping at empty boxes,\n"
      "the grid edge or |v| < 1e-3 max|v|. Output: 'x y' (or 'z y') blocks.",
      {"--out", "--plane", "--seeds", "--seed-y", "--step"});
  if (cli.positional().size() != 1) cli.fail("give one fields file");
  const std::string path = resolveH5(cli.positional()[0]);
  const std::string plane = cli.get("--plane", "xy");
  const std::size_t seeds = static_cast<std::size_t>(parseNumber(cli.get("--seeds", "15"), "--seeds"));
  plot::GriddedVelocity field;
  {
    const io::H5Reader in(path);
    const double surface = in.readScalar("flow/free_surface_mean");
    const double seed_y = cli.has("--seed-y") ? parseNumber(cli.get("--seed-y"), "--seed-y") : surface - 3.0;
    std::vector<double> horizontal, ys;
    if (plane == "xy") {
      const std::vector<double> v = in.readDoubles("mean/velocity");
      const Grid2 g = readGrid(in);
      horizontal = g.x;
      ys = g.y;
      if (v.size() != 3 * g.x.size() * g.y.size()) throw std::runtime_error(path + ": mean/velocity is not [ny, nx, 3]");
      for (std::size_t k = 0; k < g.x.size() * g.y.size(); ++k) {
        field.v_x.push_back(v[3 * k]);
        field.v_y.push_back(v[3 * k + 1]);
      }
    } else if (plane == "yz") {
      const YzVelocity f = readYzVelocity(path);
      horizontal = f.z;
      ys = f.y;
      field.v_x = f.v_z;
      field.v_y = f.v_y;
    } else {
      throw std::runtime_error("--plane = \"" + plane + "\": must be xy or yz");
    }
    field.grid = {horizontal.front(), uniformSpacing(horizontal, "grid (horizontal)"), horizontal.size(),
                  ys.front(), uniformSpacing(ys, "grid/y"), ys.size(), true};
    double max_speed = 0.0;
    for (std::size_t k = 0; k < field.v_x.size(); ++k)
      if (std::isfinite(field.v_x[k]) && std::isfinite(field.v_y[k]))
        max_speed = std::max(max_speed, std::hypot(field.v_x[k], field.v_y[k]));
    plot::StreamlineSettings s;
    s.step = cli.has("--step") ? parseNumber(cli.get("--step"), "--step") : 0.1 * field.grid.dx;
    s.max_length = 4.0 * (horizontal.size() * field.grid.dx + ys.size() * field.grid.dy);
    s.min_speed = 1e-3 * max_speed;
    const plot::TraceDomain domain = plot::domainOf(field.grid);
    const double width = domain.x_max - domain.x_min;
    const std::vector<plot::Point2> seed_points = plot::seedsOnLine(
        {domain.x_min + 0.5 * width / seeds, seed_y}, {domain.x_max - 0.5 * width / seeds, seed_y}, seeds);
    const std::vector<plot::Streamline> lines = plot::traceStreamlines(plot::samplerOf(field), domain, seed_points, s);
    io::writeTextAtomically(cli.get("--out"), plot::formatStreamlines(lines));
  }
  return 0;
}

int flowTypes(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "plot-data flow-types --out-prefix PREFIX [--psi -1,-0.5,0,0.5,1]\n"
      "Writes PREFIX<psi>.dat: streamlines of v_x = y, v_y = psi x in [-1, 1]^2 (fig6).",
      {"--out-prefix", "--psi"});
  const std::string prefix = cli.get("--out-prefix");
  for (const std::string& text : splitList(cli.get("--psi", "-1,-0.5,0,0.5,1"))) {
    const double psi = parseNumber(text, "--psi");
    io::writeTextAtomically(prefix + text + ".dat",
                            plot::formatStreamlines(plot::flowTypeStreamlines(psi, plot::FlowTypeView{})));
  }
  return 0;
}

// ---- histograms and ROI tables ---------------------------------------------------------

int histogram(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "plot-data histogram RHEOLOGY.h5|.manifest.json --quantity Q --lower A --upper B --bins N --out FILE.dat\n"
      "Writes the normalised distribution f(Q) (integral 1) over the region of interest.",
      {"--quantity", "--lower", "--upper", "--bins", "--out"});
  if (cli.positional().size() != 1) cli.fail("give one rheology file");
  const std::string path = resolveH5(cli.positional()[0]);
  const io::H5Reader in(path);
  const std::string q = cli.get("--quantity");
  if (!in.has("mean/" + q)) throw std::runtime_error(path + " has no dataset mean/" + q);
  const plot::HistogramRange range{parseNumber(cli.get("--lower"), "--lower"), parseNumber(cli.get("--upper"), "--upper"),
                                   static_cast<std::size_t>(parseNumber(cli.get("--bins"), "--bins"))};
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
  const std::vector<std::string> qs = splitList(cli.get("--quantities"));
  std::vector<std::pair<std::string, double>> filters;
  for (const std::string& f : cli.getAll("--filter")) {
    const std::size_t colon = f.find(':');
    if (colon == std::string::npos) throw std::runtime_error("--filter = \"" + f + "\": must be Q:R");
    filters.emplace_back(f.substr(0, colon), parseNumber(f.substr(colon + 1), "--filter " + f));
  }
  std::ostringstream text;
  text << "#";
  for (const std::string& q : qs) text << " " << q << " " << q << "_se";
  text << " case\n";
  bool first = true;
  for (const std::string& input : cli.positional()) {
    const std::string path = resolveH5(input);
    const io::H5Reader in(path);
    const std::vector<std::int64_t> roi = in.readInts("roi");
    std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> data;
    auto load = [&](const std::string& q) {
      if (data.count(q)) return;
      if (!in.has("mean/" + q)) throw std::runtime_error(path + " has no dataset mean/" + q);
      data[q] = {in.readDoubles("mean/" + q), in.readDoubles("stderr/" + q)};
    };
    for (const std::string& q : qs) load(q);
    for (const auto& f : filters) load(f.first);
    const double control = caseControl(in);
    if (!first) text << "\n\n";
    first = false;
    text << "# case " << fmt(control) << "  (" << path << ")\n";
    for (std::size_t k = 0; k < roi.size(); ++k) {
      if (roi[k] != 1) continue;
      bool keep = true;
      for (const std::string& q : qs) keep = keep && std::isfinite(data[q].first[k]) && std::isfinite(data[q].second[k]);
      for (const auto& f : filters) {
        const double m = data[f.first].first[k], se = data[f.first].second[k];
        keep = keep && std::isfinite(m) && std::isfinite(se) && se < f.second * std::fabs(m);
      }
      if (!keep) continue;
      for (std::size_t c = 0; c < qs.size(); ++c)
        text << (c ? " " : "") << fmt(data[qs[c]].first[k]) << " " << fmt(data[qs[c]].second[k]);
      text << " " << fmt(control) << "\n";
    }
  }
  io::writeTextAtomically(cli.get("--out"), text.str());
  return 0;
}

int densityProfile(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "plot-data density-profile FIELDS.h5|.manifest.json --out FILE.dat\n"
      "Writes 'y n n_se' with y the height above the base (profile/ of the fields file).", {"--out"});
  if (cli.positional().size() != 1) cli.fail("give one fields file");
  const std::string path = resolveH5(cli.positional()[0]);
  const io::H5Reader in(path);
  const std::vector<double> y = in.readDoubles("profile/y"), n = in.readDoubles("profile/number_density_mean"),
                            se = in.readDoubles("profile/number_density_stderr");
  const double base = in.readScalar("base_height");
  std::ostringstream text;
  text << "# y-y_base n n_se  (base at y = " << fmt(base) << ")\n";
  for (std::size_t k = 0; k < y.size(); ++k) text << fmt(y[k] - base) << " " << fmt(n[k]) << " " << fmt(se[k]) << "\n";
  io::writeTextAtomically(cli.get("--out"), text.str());
  return 0;
}

// ---- numbers: reproduced values, published claims, macros, verify -----------------------

struct Inputs {
  std::vector<std::string> bin_fields, bin_rheology, incline_rheology, incline_fields;
  json fits_bin, fits_incline, published;
  std::string profile;
  std::vector<std::string> manifests;  // for the provenance
};

const char* const kNumbersOptions =
    "  --bin-fields F...        fields of the bin cases (manifests or .h5; repeat the option)\n"
    "  --incline-fields F...    fields of the incline cases\n"
    "  --bin-rheology R...      rheology of the bin cases\n"
    "  --incline-rheology R...  rheology of the incline cases\n"
    "  --fits-bin FITS          bin fits (.json or its manifest)\n"
    "  --fits-incline FITS      incline fits\n"
    "  --published PATH         data/published.json\n"
    "  --profile NAME           the make profile (for the provenance)\n";

const std::set<std::string> kNumbersValued = {"--bin-fields", "--incline-fields", "--bin-rheology",
                                              "--incline-rheology", "--fits-bin", "--fits-incline",
                                              "--published", "--profile"};

Inputs readInputs(const io::CommandLine& cli) {
  Inputs in;
  in.bin_fields = cli.getAll("--bin-fields");
  in.incline_fields = cli.getAll("--incline-fields");
  in.bin_rheology = cli.getAll("--bin-rheology");
  in.incline_rheology = cli.getAll("--incline-rheology");
  for (const auto* list : {&in.bin_fields, &in.incline_fields, &in.bin_rheology, &in.incline_rheology})
    for (const std::string& p : *list) {
      if (endsWith(p, ".manifest.json")) in.manifests.push_back(p);
    }
  for (const char* opt : {"--fits-bin", "--fits-incline"})
    if (endsWith(cli.get(opt), ".manifest.json")) in.manifests.push_back(cli.get(opt));
  in.fits_bin = readJsonFile(resolveJson(cli.get("--fits-bin")));
  in.fits_incline = readJsonFile(resolveJson(cli.get("--fits-incline")));
  in.published = readJsonFile(cli.get("--published"));
  in.profile = cli.get("--profile", "unknown");
  if (in.bin_fields.empty() || in.bin_rheology.empty() || in.incline_rheology.empty())
    throw std::runtime_error("give --bin-fields, --bin-rheology and --incline-rheology (at least one each)");
  return in;
}

// Statistics of one rheology quantity over the ROI points of several cases, optionally
// restricted to I in (i_above, i_at_most].
struct RoiStats {
  double min = kNaN, max = kNaN, mean = kNaN;
  std::size_t count = 0;
};

RoiStats roiStats(const std::vector<std::string>& files, const std::function<double(const std::map<std::string, double>&)>& f,
                  const std::vector<std::string>& needs, double i_above = -1e300, double i_at_most = 1e300) {
  RoiStats s;
  double sum = 0.0;
  for (const std::string& input : files) {
    const std::string path = resolveH5(input);
    const io::H5Reader in(path);
    const std::vector<std::int64_t> roi = in.readInts("roi");
    std::map<std::string, std::vector<double>> data;
    for (const std::string& q : needs) {
      if (!in.has("mean/" + q)) throw std::runtime_error(path + " has no dataset mean/" + q);
      data[q] = in.readDoubles("mean/" + q);
    }
    data["I"] = in.readDoubles("mean/I");
    for (std::size_t k = 0; k < roi.size(); ++k) {
      if (roi[k] != 1) continue;
      const double i = data["I"][k];
      if (!(i > i_above && i <= i_at_most)) continue;
      std::map<std::string, double> point;
      for (const auto& [q, values] : data) point[q] = values[k];
      const double x = f(point);
      if (!std::isfinite(x)) continue;
      s.min = s.count ? std::min(s.min, x) : x;
      s.max = s.count ? std::max(s.max, x) : x;
      sum += x;
      ++s.count;
    }
  }
  if (s.count) s.mean = sum / static_cast<double>(s.count);
  return s;
}

// A fit's parameter, found key by key: fit names may hold dots ("profile_theta_19.5"),
// which a dotted path would split.
plot::ReproducedNumber fitParameter(const json& fits, const std::string& fit, const std::string& param) {
  auto child = [](const json& j, const std::string& key) {
    return j.is_object() && j.contains(key) ? j.at(key) : json(nullptr);
  };
  const json entry = child(child(child(child(fits, "fits"), fit), "params"), param);
  const json bound = child(entry, "at_bound");
  const json goodness = child(child(child(fits, "fits"), fit), "goodness");
  const json good = child(goodness, "good");
  const std::string quality =
      good.is_boolean() && !good.get<bool>() ? child(goodness, "verdict").get<std::string>() : std::string();
  return {numberOrNaN(child(entry, "value")), numberOrNaN(child(entry, "se")), kNaN, kNaN,
          bound.is_string() ? bound.get<std::string>() : std::string(), quality};
}

// Every reproduced number that data/published.json can name ("source" of a claim).
std::map<std::string, plot::ReproducedNumber> reproducedNumbers(const Inputs& in) {
  std::map<std::string, plot::ReproducedNumber> r;
  for (const std::string& input : in.bin_fields) {
    const io::H5Reader f(resolveH5(input));
    const double d = caseControl(f);
    r["mass_rate_D" + fmt(d)] = {f.readScalar("flow/mass_rate_mean"), f.readScalar("flow/mass_rate_stderr"), kNaN, kNaN};
    r["free_surface_D" + fmt(d)] = {f.readScalar("flow/free_surface_mean"), kNaN, kNaN, kNaN};
  }
  for (const auto& [family, fits] : {std::pair<std::string, const json&>{"bin", in.fits_bin}, {"incline", in.fits_incline}}) {
    const json all = at(fits, "fits");
    if (!all.is_object()) continue;
    for (const auto& [name, fit] : all.items()) {
      const json params = at(fit, "params");
      if (!params.is_object()) continue;
      for (const auto& [p, value] : params.items()) r[family + "." + name + "." + p] = fitParameter(fits, name, p);
    }
    const json re = at(fits, "derived.reynolds");
    r[family + ".Re_max"] = {numberOrNaN(at(re, "max")), kNaN, numberOrNaN(at(re, "min")), numberOrNaN(at(re, "max"))};
  }
  auto value = [](const std::string& q) {
    return [q](const std::map<std::string, double>& p) { return p.at(q); };
  };
  const RoiStats i_bin = roiStats(in.bin_rheology, value("I"), {});
  r["bin.I_max"] = {i_bin.max, kNaN, i_bin.min, i_bin.max};
  const RoiStats re_g = roiStats(in.bin_rheology, value("Re_G"), {"Re_G"});
  r["bin.Re_G_max"] = {re_g.max, kNaN, re_g.min, re_g.max};
  const RoiStats mu_low = roiStats(in.bin_rheology, value("mu"), {"mu"}, -1e300, 0.02);
  r["bin.mu_range_I_below_0.02"] = {kNaN, kNaN, mu_low.min, mu_low.max};
  const RoiStats phi_low = roiStats(in.bin_rheology, value("phi"), {"phi"}, -1e300, 0.03);
  r["bin.phi_range_I_at_most_0.03"] = {kNaN, kNaN, phi_low.min, phi_low.max};
  const RoiStats n1 = roiStats(in.bin_rheology, value("N1"), {"N1"});
  r["bin.N1_mean"] = {n1.mean, kNaN, n1.min, n1.max};
  const RoiStats n2 = roiStats(in.bin_rheology, value("N2"), {"N2"});
  r["bin.N2_mean"] = {n2.mean, kNaN, n2.min, n2.max};
  auto ratio = [](const std::string& a, const std::string& b) {
    return [a, b](const std::map<std::string, double>& p) { return p.at(a) / p.at(b); };
  };
  const RoiStats px = roiStats(in.bin_rheology, ratio("P_x", "P_y"), {"P_x", "P_y"});
  r["bin.P_x_over_P_y_mean"] = {px.mean, kNaN, px.min, px.max};
  const RoiStats pz = roiStats(in.bin_rheology, ratio("P_z", "P_y"), {"P_z", "P_y"});
  r["bin.P_z_over_P_y_mean"] = {pz.mean, kNaN, pz.min, pz.max};
  const RoiStats ux = roiStats(in.bin_rheology, ratio("u_x", "u_y"), {"u_x", "u_y"});
  r["bin.u_x_over_u_y_mean"] = {ux.mean, kNaN, ux.min, ux.max};
  const RoiStats uz = roiStats(in.bin_rheology, ratio("u_z", "u_y"), {"u_z", "u_y"});
  r["bin.u_z_over_u_y_mean"] = {uz.mean, kNaN, uz.min, uz.max};
  const RoiStats i_incline = roiStats(in.incline_rheology, value("I"), {});
  r["incline.I_max"] = {i_incline.max, kNaN, i_incline.min, i_incline.max};
  return r;
}

struct Claim {
  std::string name, source, description, cite;
  plot::PublishedClaim claim;
};

std::vector<Claim> publishedClaims(const json& published) {
  const json list = at(published, "claims");
  if (!list.is_array()) throw std::runtime_error("published.json: 'claims' must be an array");
  std::vector<Claim> claims;
  for (const json& c : list) {
    Claim k;
    k.name = c.at("name").get<std::string>();
    const std::string where = "published.json claim '" + k.name + "'";
    if (!c.contains("source") || !c.contains("cite") || !c.contains("kind"))
      throw std::runtime_error(where + " needs source, kind and cite");
    k.source = c.at("source").get<std::string>();
    k.description = c.value("description", k.name);
    k.cite = c.at("cite").get<std::string>();
    k.claim.kind = plot::parseClaimKind(c.at("kind").get<std::string>());
    if (k.claim.kind == plot::ClaimKind::kRange) {
      const json range = c.at("range");
      if (!range.is_array() || range.size() != 2) throw std::runtime_error(where + ": range must be [lower, upper]");
      k.claim.lower = range[0].get<double>();
      k.claim.upper = range[1].get<double>();
    } else {
      if (!c.contains("value") || !c.at("value").is_number()) throw std::runtime_error(where + ": value must be a number");
      k.claim.value = c.at("value").get<double>();
    }
    const json tol = c.value("tolerance", json::object());
    k.claim.absolute_tolerance = tol.value("absolute", 0.0);
    k.claim.relative_tolerance = tol.value("relative", 0.0);
    if (k.claim.absolute_tolerance < 0 || k.claim.relative_tolerance < 0)
      throw std::runtime_error(where + ": tolerances must be >= 0");
    claims.push_back(k);
  }
  return claims;
}

struct Comparison {
  Claim claim;
  plot::ReproducedNumber reproduced;
  plot::Verdict verdict;
};

std::vector<Comparison> compareAll(const Inputs& in) {
  const std::map<std::string, plot::ReproducedNumber> numbers = reproducedNumbers(in);
  std::vector<Comparison> out;
  for (const Claim& c : publishedClaims(in.published)) {
    const auto it = numbers.find(c.source);
    const plot::ReproducedNumber r = it == numbers.end() ? plot::ReproducedNumber{kNaN, kNaN, kNaN, kNaN} : it->second;
    out.push_back({c, r, plot::compareWithPublished(c.claim, r)});
  }
  return out;
}

// A reproduced number's key as a gnuplot variable: "incline.jop.I0" -> incline_jop_I0.
std::string gnuplotVariable(std::string key) {
  for (char& ch : key)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return key;
}

std::string significant(double x, int digits) {
  if (!std::isfinite(x)) return "n/a";
  std::ostringstream s;
  s << std::setprecision(digits) << x;
  return s.str();
}

std::string publishedText(const plot::PublishedClaim& c) {
  switch (c.kind) {
    case plot::ClaimKind::kValue: return significant(c.value, 6);
    case plot::ClaimKind::kUpperBound: return "< " + significant(c.value, 6);
    case plot::ClaimKind::kLowerBound: return "> " + significant(c.value, 6);
    case plot::ClaimKind::kRange: return significant(c.lower, 4) + " to " + significant(c.upper, 4);
  }
  return "";
}

std::string reproducedText(const Comparison& c) {
  const plot::ReproducedNumber& r = c.reproduced;
  if (c.claim.claim.kind == plot::ClaimKind::kRange) return significant(r.min, 4) + " to " + significant(r.max, 4);
  std::string text = significant(r.value, 4);
  if (std::isfinite(r.standard_error)) text += " +- " + significant(r.standard_error, 2);
  if (!r.bound.empty()) text += " (on its " + r.bound + " bound)";
  return text;
}

std::string toleranceText(const plot::PublishedClaim& c) {
  std::string t;
  if (c.absolute_tolerance > 0) t += significant(c.absolute_tolerance, 3);
  if (c.relative_tolerance > 0) t += (t.empty() ? "" : " + ") + significant(100 * c.relative_tolerance, 3) + "%";
  return t.empty() ? "0" : t;
}

// A number from a poor fit (issue 21) says so beside pass or deviation.
std::string statusText(const Comparison& c) {
  if (!c.verdict.available) return "MISSING";
  const std::string poor = c.reproduced.fit_quality.empty() ? "" : " (poor fit)";
  return (c.verdict.passed ? "pass" : "DEVIATION") + poor;
}

std::string latexEscape(const std::string& s) {
  std::string out;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const char ch = s[k];
    if (ch == '_' || ch == '%' || ch == '&' || ch == '#') out += '\\';
    if (ch == '^' || ch == '~') {
      out += ch == '^' ? "\\textasciicircum{}" : "\\textasciitilde{}";
      continue;
    }
    if (ch == '<' || ch == '>') {
      const bool or_equal = k + 1 < s.size() && s[k + 1] == '=';  // "<=" and ">=" as one sign
      out += or_equal ? (ch == '<' ? "$\\leq$" : "$\\geq$") : std::string("$") + ch + "$";
      k += or_equal ? 1 : 0;
      continue;
    }
    out += ch;
  }
  return out;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t pos = s.find(from); pos != std::string::npos; pos = s.find(from, pos + to.size()))
    s.replace(pos, from.size(), to);
  return s;
}

// The range part of a fit's filter description ("I > 0.02, se/|mu| < 0.2" gives
// "$I > 0.02$"; "all I" gives "all $I$") in LaTeX.
std::string latexRange(const std::string& description) {
  std::string range = description.substr(0, description.find(", "));
  if (range.rfind("all ", 0) == 0) return "all $" + range.substr(4) + "$";
  range = replaceAll(replaceAll(range, "<=", "\\le"), ">=", "\\ge");
  return "$" + range + "$";
}

// A LaTeX macro name from any key: letters kept, words capitalised, digits spelled.
std::string macroName(const std::string& prefix, const std::string& key) {
  static const char* const kDigits[] = {"Zero", "One", "Two", "Three", "Four", "Five", "Six", "Seven", "Eight", "Nine"};
  std::string name = prefix;
  bool capital = true;
  for (char ch : key) {
    if (std::isalpha(static_cast<unsigned char>(ch))) {
      name += capital ? static_cast<char>(std::toupper(static_cast<unsigned char>(ch))) : ch;
      capital = false;
    } else if (std::isdigit(static_cast<unsigned char>(ch))) {
      name += kDigits[ch - '0'];
      capital = true;
    } else {
      capital = true;
    }
  }
  return name;
}

int verify(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      std::string("plot-data verify --out VERIFY.txt --latex TABLE.tex [options]\n"
                  "Compares every claim of published.json with the reproduced number it names and\n"
                  "writes a pass/deviation table (printed too). A deviation is listed, never hidden; a\n"
                  "number from a fit whose goodness verdict is poor is marked (poor fit); a claim without a\n"
                  "reproduced number is MISSING (`make verify` fails on one). The exit status is 1 when\n"
                  "an input is missing or unreadable.\n") + kNumbersOptions,
      [] { auto s = kNumbersValued; s.insert("--out"); s.insert("--latex"); return s; }());
  const Inputs in = readInputs(cli);
  const std::vector<Comparison> rows = compareAll(in);
  std::ostringstream text, tex;
  std::size_t passed = 0, missing = 0, poor = 0;
  text << "# verify (" << in.profile << " profile): reproduced vs published (Bhateja & Khakhar)\n";
  text << std::left << std::setw(34) << "# claim" << std::setw(16) << "published" << std::setw(28) << "reproduced"
       << std::setw(14) << "tolerance" << "status\n";
  tex << "\\begin{tabular}{llllll}\n\\toprule\nClaim & Published & Reproduced & Tolerance & Status & Source \\\\\n\\midrule\n";
  for (const Comparison& c : rows) {
    passed += c.verdict.passed ? 1 : 0;
    missing += c.verdict.available ? 0 : 1;
    poor += c.reproduced.fit_quality.empty() ? 0 : 1;
    text << std::left << std::setw(34) << c.claim.name << std::setw(16) << publishedText(c.claim.claim) << std::setw(28)
         << reproducedText(c) << std::setw(14) << toleranceText(c.claim.claim) << statusText(c) << "\n";
    tex << latexEscape(c.claim.description) << " & " << latexEscape(publishedText(c.claim.claim)) << " & "
        << replaceAll(latexEscape(reproducedText(c)), "+-", "$\\pm$") << " & " << latexEscape(toleranceText(c.claim.claim))
        << " & " << (c.verdict.passed && c.reproduced.fit_quality.empty() ? "pass" : "\\textbf{" + statusText(c) + "}") << " & "
        << latexEscape(c.claim.cite) << " \\\\\n";
  }
  text << "# " << passed << " of " << rows.size() << " claims within tolerance; " << rows.size() - passed
       << " deviations listed above (" << missing << " missing); " << poor << " from fits that fit poorly\n";
  tex << "\\bottomrule\n\\end{tabular}\n";
  io::writeTextAtomically(cli.get("--out"), text.str());
  io::writeTextAtomically(cli.get("--latex"), tex.str());
  std::cout << text.str();
  return 0;
}

// One case's resolved config (the "config" root attribute of its fields or rheology file,
// the run manifests' config) as the report's model parameters.
plot::CaseParameters caseParameters(const std::string& input) {
  const std::string path = resolveH5(input);
  const io::H5Reader f(path);
  if (!f.hasString("config")) throw std::runtime_error(path + " records no config");
  json c;
  try {
    c = json::parse(f.readString("config"));
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": config is not valid JSON (" + e.what() + ")");
  }
  plot::CaseParameters p;
  p.particle_count = numberOrNaN(at(c, "particles.count"));
  p.diameter_min = numberOrNaN(at(c, "particles.diameter_min"));
  p.diameter_max = numberOrNaN(at(c, "particles.diameter_max"));
  p.density = numberOrNaN(at(c, "particles.density"));
  p.stiffness = numberOrNaN(at(c, "contact.stiffness"));
  p.restitution = numberOrNaN(at(c, "contact.restitution"));
  p.friction = numberOrNaN(at(c, "contact.friction"));
  const json damping = at(c, "contact.damping_model");
  if (damping.is_string()) p.damping_model = damping.get<std::string>();
  p.dt = numberOrNaN(at(c, "run.dt"));
  p.steps = numberOrNaN(at(c, "run.steps"));
  p.sample_start_time = numberOrNaN(at(c, "run.sample_start_time"));
  p.sample_interval_steps = numberOrNaN(at(c, "run.sample_interval_steps"));
  p.coarse_grain_width = numberOrNaN(at(c, "coarse_grain.width"));
  p.steady_window = numberOrNaN(at(c, "steady.window"));
  p.max_drift_rate = numberOrNaN(at(c, "steady.max_drift_rate"));
  p.steady_significance = numberOrNaN(at(c, "steady.significance"));
  p.bin_width = numberOrNaN(at(c, "bin.width"));
  p.bin_thickness = numberOrNaN(at(c, "bin.thickness"));
  p.outlet_width = numberOrNaN(at(c, "bin.outlet_width"));
  p.reinsert_min_height = numberOrNaN(at(c, "bin.reinsert_min_height"));
  p.reinsert_max_height = numberOrNaN(at(c, "bin.reinsert_max_height"));
  p.incline_length = numberOrNaN(at(c, "incline.length"));
  p.incline_width = numberOrNaN(at(c, "incline.width"));
  p.angle_deg = numberOrNaN(at(c, "incline.angle_deg"));
  p.base_thickness = numberOrNaN(at(c, "incline.base_thickness"));
  return p;
}

int macros(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      std::string("plot-data macros --out NUMBERS.tex --gnuplot VARS.gp [options]\n"
                  "Writes \\newcommand{\\rep...}{value} for every reproduced number (mass rates, every\n"
                  "fit parameter and its se, ROI statistics), \\pub... for every published value,\n"
                  "verify counts, the provenance (profile, runs, program version), the model and\n"
                  "protocol of each family from the resolved config its fields record (\\bin...,\n"
                  "\\incline..., and \\model... for what both share); and the fit\n"
                  "parameters as gnuplot variables (family_fit_param, ..._se).\n") + kNumbersOptions,
      [] { auto s = kNumbersValued; s.insert("--out"); s.insert("--gnuplot"); return s; }());
  const Inputs in = readInputs(cli);
  std::ostringstream tex, gp;
  tex << "% generated by plot-data macros: every number of the report; do not edit\n";
  gp << "# generated by plot-data macros: fit parameters for the figure keys\n";
  auto command = [&](const std::string& name, const std::string& value) {
    tex << "\\newcommand{\\" << name << "}{" << value << "}\n";
  };
  for (const auto& [key, r] : reproducedNumbers(in)) {
    const std::string name = macroName("rep", key);
    command(name, significant(r.value, 4));
    command(name + "Se", significant(r.standard_error, 2));
    command(name + "Min", significant(r.min, 3));
    command(name + "Max", significant(r.max, 3));
    const std::string var = gnuplotVariable(key);
    gp << var << " = " << (std::isfinite(r.value) ? fmt(r.value) : "NaN") << "\n"
       << var << "_se = " << (std::isfinite(r.standard_error) ? fmt(r.standard_error) : "NaN") << "\n";
  }
  for (const auto& [family, fits] : {std::pair<std::string, const json&>{"bin", in.fits_bin}, {"incline", in.fits_incline}}) {
    const json all = at(fits, "fits");
    if (!all.is_object()) continue;
    for (const auto& [name, fit] : all.items()) {
      // how well it fits (issue 21), for the figure keys and the captions
      const json reduced = at(fit, "goodness.reduced_chi2"), good = at(fit, "goodness.good");
      const std::string fit_var = gnuplotVariable(family + "." + name);
      gp << fit_var << "_chi2dof = " << (reduced.is_number() ? fmt(reduced.get<double>()) : "NaN") << "\n"
         << fit_var << "_poor = " << (good.is_boolean() && !good.get<bool>() ? 1 : 0) << "\n";
      command(macroName("rep", family + "." + name + ".chiTwoDof"),
              reduced.is_number() ? significant(reduced.get<double>(), 3) : "n/a");
      command(macroName("rep", family + "." + name + ".verdict"),
              at(fit, "goodness.verdict").is_string() ? latexEscape(at(fit, "goodness.verdict").get<std::string>())
                                                      : "not assessed");
      const json used = at(fit, "n_used");
      command(macroName("rep", family + "." + name + ".nUsed"), used.is_number() ? used.dump() : "n/a");
      // the fit's range and filter as the fit stage applied them, for the captions
      const json description = at(fit, "filter.description");
      command(macroName("rep", family + "." + name + ".range"),
              description.is_string() ? latexRange(description.get<std::string>()) : "n/a");
      command(macroName("rep", family + "." + name + ".maxRelativeSe"),
              significant(numberOrNaN(at(fit, "filter.max_relative_se")), 3));
      // a parameter the fit held at a given value (the profile's m) and where that came from
      const json fixed = at(fit, "fixed_params"), fixed_source = at(fit, "fixed_params_source");
      if (fixed.is_object()) {
        for (const auto& [param, value] : fixed.items()) {
          const std::string key = family + "." + name + "." + param;
          const json source = at(fixed_source, param);
          command(macroName("rep", key) + "Fixed", significant(numberOrNaN(value), 4));
          command(macroName("rep", key) + "Source",
                  source.is_string() ? latexEscape(source.get<std::string>()) : "n/a");
          gp << gnuplotVariable(key) << " = " << (value.is_number() ? fmt(value.get<double>()) : "NaN") << "\n";
        }
      }
      // "\pm se" after each fitted value, or why there is none (a parameter held on a bound)
      const json params = at(fit, "params");
      if (!params.is_object()) continue;
      for (const auto& item : params.items()) {
        const std::string key = family + "." + name + "." + item.key();
        const plot::ReproducedNumber r = fitParameter(fits, name, item.key());
        gp << gnuplotVariable(key) << "_at_bound = " << (r.bound.empty() ? 0 : 1) << "\n";
        command(macroName("rep", key) + "Pm",
                !r.bound.empty() ? "\\ (\\text{on its " + r.bound + " bound})"
                : std::isfinite(r.standard_error) ? "\\pm " + significant(r.standard_error, 2)
                                                  : std::string("\\ (\\text{no s.e.})"));
      }
    }
  }
  const std::vector<Comparison> rows = compareAll(in);
  std::size_t passed = 0;
  for (const Comparison& c : rows) {
    passed += c.verdict.passed ? 1 : 0;
    const std::string name = macroName("pub", c.claim.name);
    command(name, latexEscape(publishedText(c.claim.claim)));
    command(name + "Value", significant(c.claim.claim.kind == plot::ClaimKind::kRange ? c.claim.claim.lower : c.claim.claim.value, 6));
    command(name + "Upper", significant(c.claim.claim.upper, 6));
  }
  command("verifyClaims", std::to_string(rows.size()));
  command("verifyPassed", std::to_string(passed));
  command("verifyDeviations", std::to_string(rows.size() - passed));
  command("profileName", in.profile);
  // Provenance: the runs behind the fields and the program versions of the manifests.
  std::set<std::string> versions;
  for (const std::string& m : in.manifests) versions.insert(io::readVerifiedManifest(m).version);
  std::string version_list;
  for (const std::string& v : versions) version_list += (version_list.empty() ? "" : ", ") + v;
  command("programVersion", latexEscape(version_list.empty() ? "unknown" : version_list));
  auto runsOf = [](const std::vector<std::string>& files) {
    if (files.empty()) return std::string("0");
    const io::H5Reader f(resolveH5(files.front()));
    return fmt(f.readScalar("num_runs"));
  };
  command("numBinRuns", runsOf(in.bin_fields));
  // The model and protocol: each family's resolved config (from the fields; for an
  // incline without fields, from its rheology), then what both families share.
  auto parametersOf = [](const std::vector<std::string>& files) {
    std::vector<plot::CaseParameters> cases;
    for (const std::string& file : files) cases.push_back(caseParameters(file));
    return cases;
  };
  const std::vector<plot::CaseParameters> bin_cases = parametersOf(in.bin_fields);
  const std::vector<plot::CaseParameters> incline_cases =
      parametersOf(in.incline_fields.empty() ? in.incline_rheology : in.incline_fields);
  std::vector<plot::CaseParameters> all_cases = bin_cases;
  all_cases.insert(all_cases.end(), incline_cases.begin(), incline_cases.end());
  const double bin_runs = io::H5Reader(resolveH5(in.bin_fields.front())).readScalar("num_runs");
  const double incline_runs =
      io::H5Reader(resolveH5((in.incline_fields.empty() ? in.incline_rheology : in.incline_fields).front()))
          .readScalar("num_runs");
  for (const plot::Macro& m : plot::familyMacros("bin", bin_cases, bin_runs)) command(m.name, m.value);
  for (const plot::Macro& m : plot::familyMacros("incline", incline_cases, incline_runs)) command(m.name, m.value);
  for (const plot::Macro& m : plot::materialMacros("model", all_cases)) command(m.name, m.value);
  // The bin's region of interest (the transform stage's clearances, recorded on its output).
  {
    const io::H5Reader r(resolveH5(in.bin_rheology.front()));
    const json t = r.hasString("transform_config") ? json::parse(r.readString("transform_config")) : json::object();
    command("binRoiBaseClearance", plot::latexNumber(numberOrNaN(at(t, "roi_base_clearance"))));
    command("binRoiSurfaceClearance", plot::latexNumber(numberOrNaN(at(t, "roi_surface_clearance"))));
  }
  command("numInclineRuns", runsOf(in.incline_fields));
  command("numBinCases", std::to_string(in.bin_fields.size()));
  command("numInclineCases", std::to_string(in.incline_rheology.size()));
  io::writeTextAtomically(cli.get("--out"), tex.str());
  io::writeTextAtomically(cli.get("--gnuplot"), gp.str());
  return 0;
}

int phiTable(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "plot-data phi-table --fits-bin FITS --fits-incline FITS --published data/published.json\n"
      "                    --latex TABLE.tex --text TABLE.txt\n"
      "Table 1 of the paper: phi = phi_m - r I^s fitted (value +- se) beside the published values.",
      {"--fits-bin", "--fits-incline", "--published", "--latex", "--text"});
  const json bin = readJsonFile(resolveJson(cli.get("--fits-bin")));
  const json incline = readJsonFile(resolveJson(cli.get("--fits-incline")));
  const json published = readJsonFile(cli.get("--published"));
  struct Row {
    std::string label, latex_label;
    const json* fits;
    std::string fit, published_prefix;
  };
  const std::vector<Row> rows = {{"Inclined surface flow", "Inclined surface flow", &incline, "phi", "table1_incline"},
                                 {"Bin flow (I <= 0.03)", "Bin flow ($I\\leq 0.03$)", &bin, "phi_low_I", "table1_bin_low_I"},
                                 {"Bin flow (I > 0.03)", "Bin flow ($I > 0.03$)", &bin, "phi_high_I", "table1_bin_high_I"}};
  std::map<std::string, double> pub;
  for (const Claim& c : publishedClaims(published)) pub[c.name] = c.claim.value;
  std::ostringstream text, tex;
  text << "# Table 1: phi = phi_m - r I^s; reproduced value +- se [published]\n"
       << std::left << std::setw(24) << "# system" << std::setw(28) << "phi_m" << std::setw(28) << "r" << "s\n";
  tex << "\\begin{tabular}{lccc}\n\\toprule\n & $\\phi_m$ & $r$ & $s$ \\\\\n\\midrule\n";
  for (const Row& row : rows) {
    text << std::left << std::setw(24) << row.label;
    tex << row.latex_label;
    for (const std::string p : {"phi_m", "r", "s"}) {
      const plot::ReproducedNumber r = fitParameter(*row.fits, row.fit, p);
      const auto it = pub.find(row.published_prefix + "_" + p);
      const std::string published_value = it == pub.end() ? "n/a" : significant(it->second, 4);
      // a parameter held on its bound has no se: the cell says which bound instead
      const bool held = !r.bound.empty();
      const std::string cell = significant(r.value, 3) + (held ? " (" + r.bound + " bound)"
                                                               : " +- " + significant(r.standard_error, 2));
      text << std::setw(28) << (cell + " [" + published_value + "]");
      tex << " & $" << significant(r.value, 3)
          << (held ? "$ (" + r.bound + " bound)" : " \\pm " + significant(r.standard_error, 2) + "$") << " ("
          << published_value << ")";
    }
    text << "\n";
    tex << " \\\\\n";
  }
  tex << "\\bottomrule\n\\end{tabular}\n";
  io::writeTextAtomically(cli.get("--text"), text.str());
  io::writeTextAtomically(cli.get("--latex"), tex.str());
  return 0;
}

// ---- continuum vs DEM (issue 9) ----------------------------------------------------------

// A case's name from its input path: build/x/rheology/bin_D8.manifest.json -> bin_D8.
std::string caseName(const std::string& input) {
  std::string name = std::filesystem::path(input).filename().string();
  for (const std::string suffix : {".manifest.json", ".h5"})
    if (endsWith(name, suffix)) return name.substr(0, name.size() - suffix.size());
  return name;
}

// The published value of a claim whose source is `source` (kind value), NaN if none.
double publishedValue(const json& published, const std::string& source) {
  for (const Claim& c : publishedClaims(published))
    if (c.source == source && c.claim.kind == plot::ClaimKind::kValue) return c.claim.value;
  return kNaN;
}

// The continuum bin solution of one outlet: its velocity on its own nodes (periodic in x).
plot::GriddedVelocity continuumBinVelocity(const io::H5Reader& in, const std::string& group) {
  io::Shape shape;
  const std::vector<double> v = in.readDoubles(group + "/velocity", &shape);
  const std::vector<double> xs = in.readDoubles(group + "/grid/x"), ys = in.readDoubles(group + "/grid/y");
  if (shape.size() != 3 || shape[0] != ys.size() || shape[1] != xs.size() || shape[2] != 2)
    throw std::runtime_error(group + "/velocity is not [ny, nx, 2] on " + group + "/grid");
  plot::GriddedVelocity f;
  f.grid = {xs.front(), uniformSpacing(xs, group + "/grid/x"), xs.size(), ys.front(),
            uniformSpacing(ys, group + "/grid/y"), ys.size(), true};
  for (std::size_t k = 0; k < xs.size() * ys.size(); ++k) {
    f.v_x.push_back(v[2 * k]);
    f.v_y.push_back(v[2 * k + 1]);
  }
  return f;
}

int continuumCompare(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "plot-data continuum-compare --continuum CONTINUUM.h5|.manifest.json --bin-fields F... --bin-rheology R...\n"
      "                            --incline-rheology R... --out-dir DIR --macros FILE.tex\n"
      "                            [--published data/published.json] [--seeds N]\n"
      "The continuum solution (the `continuum` stage) beside the DEM it models. Repeat\n"
      "--bin-fields, --bin-rheology, --incline-rheology once per case; bin cases pair by D_o,\n"
      "incline cases with the continuum angle they equal. Writes to DIR (CASE = input file stem):\n"
      "  continuum_vs_dem_mass_rate.dat        D_o continuum DEM DEM_se paper\n"
      "  continuum_vs_dem_outlet_CASE.dat      x v_y(continuum) v_y(DEM) se  at the lowest DEM row\n"
      "  continuum_vs_dem_centreline_CASE.dat  y v_y(continuum) v_y(DEM) se  at x = 0 (both\n"
      "                                        interpolated linearly between columns)\n"
      "  speed_map_continuum_CASE.dat          continuum |v| on the DEM grid ('x y |v|' blocks;\n"
      "                                        bilinear, x periodic, NaN outside its rows)\n"
      "  speed_map_dem_CASE.dat                DEM mean/speed of the rheology file\n"
      "  streamlines_continuum_CASE.dat        streamlines of the continuum (N seeds, default 15,\n"
      "                                        3 below the lower of its top row and the DEM surface)\n"
      "  continuum_vs_dem_profile_CASE.dat     incline: index 0 DEM 'y-y_base v_x se' (x-average of\n"
      "                                        mean/v_x), index 1 continuum 'y v_x'\n"
      "  continuum_vs_dem_summary.txt          all the numbers\n"
      "and FILE.tex: \\contMassRateD<D>, \\contDemMassRateD<D> (+ Se), \\contMassRateRatioD<D>,\n"
      "\\contMaxRelSpeedDiff and \\contMeanRelSpeedDiff (|v_c - v_d| / v_d over the DEM region of\n"
      "interest of every outlet; per outlet with the suffix D<D>), \\contSurfaceVelocityA<theta>\n"
      "and \\contDemSurfaceVelocityA<theta> (digits spelled, as plot-data macros names them).",
      {"--continuum", "--bin-fields", "--bin-rheology", "--incline-rheology", "--out-dir", "--macros", "--published",
       "--seeds"});
  const std::vector<std::string> bin_fields = cli.getAll("--bin-fields"), bin_rheology = cli.getAll("--bin-rheology"),
                                  incline_rheology = cli.getAll("--incline-rheology");
  if (bin_fields.empty() || bin_fields.size() != bin_rheology.size())
    throw std::runtime_error("give one --bin-rheology per --bin-fields (at least one)");
  const std::string dir = cli.get("--out-dir");
  const std::size_t seeds = static_cast<std::size_t>(parseNumber(cli.get("--seeds", "15"), "--seeds"));
  const json published = cli.has("--published") ? readJsonFile(cli.get("--published")) : json::object();
  const std::string continuum_path = resolveH5(cli.get("--continuum"));
  const io::H5Reader continuum(continuum_path);
  auto out = [&](const std::string& name) { return (std::filesystem::path(dir) / name).string(); };

  std::ostringstream summary, tex, rates;
  summary << "# continuum (" << continuum_path << ") vs DEM\n";
  tex << "% generated by plot-data continuum-compare: the continuum section's numbers; do not edit\n";
  auto command = [&](const std::string& key, double value, int digits) {
    tex << "\\newcommand{\\" << macroName("cont", key) << "}{" << significant(value, digits) << "}\n";
  };
  rates << "# D_o continuum DEM DEM_se paper  (mass flow rate, units of the DEM's flow/mass_rate_mean; paper NaN if not published)\n";
  summary << "# D_o  continuum  DEM +- se  paper  continuum/DEM  max|dv|/v  mean|dv|/v (ROI)  ROI points\n";
  std::vector<double> all_model, all_reference;
  std::vector<std::int64_t> all_mask;
  for (std::size_t c = 0; c < bin_fields.size(); ++c) {
    const io::H5Reader fields(resolveH5(bin_fields[c]));
    const io::H5Reader rheology(resolveH5(bin_rheology[c]));
    const double d = caseControl(fields);
    if (caseControl(rheology) != d)
      throw std::runtime_error(bin_fields[c] + " and " + bin_rheology[c] + " are different outlets");
    const std::string group = "bin/D" + fmt(d), name = caseName(bin_fields[c]);
    if (continuum.hasString("bin/undetermined")) {  // not solved: each file says why
      const std::string why = "# continuum bin not solved: " + continuum.readString("bin/undetermined") + "\n";
      for (const char* file : {"speed_map_continuum_", "speed_map_dem_", "continuum_vs_dem_outlet_",
                               "continuum_vs_dem_centreline_", "streamlines_continuum_"})
        io::writeTextAtomically(out(std::string(file) + name + ".dat"), why);
      summary << fmt(d) << "  not solved\n";
      continue;
    }
    if (!continuum.has(group + "/velocity")) throw std::runtime_error(continuum_path + " has no " + group);
    const plot::GriddedVelocity model = continuumBinVelocity(continuum, group);
    const double rate = continuum.readScalar(group + "/mass_flow_rate"),
                 dem_rate = fields.readScalar("flow/mass_rate_mean"), dem_se = fields.readScalar("flow/mass_rate_stderr"),
                 paper = publishedValue(published, "mass_rate_D" + fmt(d));
    rates << fmt(d) << " " << fmt(rate) << " " << fmt(dem_rate) << " " << fmt(dem_se) << " " << fmt(paper) << "\n";

    // The DEM grid, its mean velocity and speed; the continuum resampled onto it.
    const Grid2 g = readGrid(fields);
    const std::size_t nx = g.x.size(), ny = g.y.size();
    const std::vector<double> v = fields.readDoubles("mean/velocity"), v_se = fields.readDoubles("stderr/velocity");
    const std::vector<double> dem_speed = rheology.readDoubles("mean/speed");
    const std::vector<std::int64_t> roi = rheology.readInts("roi");
    const Grid2 gr = readGrid(rheology);
    if (v.size() != 3 * nx * ny || v_se.size() != v.size() || gr.x != g.x || gr.y != g.y ||
        dem_speed.size() != nx * ny || roi.size() != nx * ny)
      throw std::runtime_error(bin_fields[c] + " and " + bin_rheology[c] + " disagree on the [ny, nx] grid");
    const plot::ResampledVelocity on_dem = plot::resampleVelocity(model, g.x, g.y);
    io::writeTextAtomically(out("speed_map_continuum_" + name + ".dat"),
                            formatMap(g.x, g.y, on_dem.speed, "x y |v| continuum on the DEM grid, D_o = " + fmt(d)));
    io::writeTextAtomically(out("speed_map_dem_" + name + ".dat"),
                            formatMap(g.x, g.y, dem_speed, "x y |v| DEM mean/speed, D_o = " + fmt(d)));
    const plot::RelativeDifference diff = plot::relativeDifference(on_dem.speed, dem_speed, roi);
    all_model.insert(all_model.end(), on_dem.speed.begin(), on_dem.speed.end());
    all_reference.insert(all_reference.end(), dem_speed.begin(), dem_speed.end());
    all_mask.insert(all_mask.end(), roi.begin(), roi.end());

    // v_y at the lowest DEM row (the outlet plane), continuum at the same points.
    std::ostringstream outlet;
    outlet << "# x v_y(continuum) v_y(DEM) v_y_se(DEM) at y = " << fmt(g.y[0]) << ", D_o = " << fmt(d) << "\n";
    for (std::size_t i = 0; i < nx; ++i)
      outlet << fmt(g.x[i]) << " " << fmt(on_dem.v_y[i]) << " " << fmt(v[3 * i + 1]) << " " << fmt(v_se[3 * i + 1]) << "\n";
    io::writeTextAtomically(out("continuum_vs_dem_outlet_" + name + ".dat"), outlet.str());

    // v_y on the centreline x = 0: the DEM's v_y and se interpolated like the continuum.
    plot::GriddedVelocity dem_vy, dem_vy_se;
    dem_vy.grid = dem_vy_se.grid = {g.x.front(), uniformSpacing(g.x, "grid/x"), nx, g.y.front(),
                                    uniformSpacing(g.y, "grid/y"), ny, true};
    for (std::size_t k = 0; k < nx * ny; ++k) {
      dem_vy.v_x.push_back(0.0);
      dem_vy.v_y.push_back(v[3 * k + 1]);
      dem_vy_se.v_x.push_back(0.0);
      dem_vy_se.v_y.push_back(v_se[3 * k + 1]);
    }
    const plot::ResampledVelocity model_c = plot::resampleVelocity(model, {0.0}, g.y),
                                  dem_c = plot::resampleVelocity(dem_vy, {0.0}, g.y),
                                  dem_c_se = plot::resampleVelocity(dem_vy_se, {0.0}, g.y);
    std::ostringstream centre;
    centre << "# y v_y(continuum) v_y(DEM) v_y_se(DEM) at x = 0, D_o = " << fmt(d) << "\n";
    for (std::size_t j = 0; j < ny; ++j)
      if (std::isfinite(dem_c.v_y[j]) || std::isfinite(model_c.v_y[j]))
        centre << fmt(g.y[j]) << " " << fmt(model_c.v_y[j]) << " " << fmt(dem_c.v_y[j]) << " " << fmt(dem_c_se.v_y[j])
               << "\n";
    io::writeTextAtomically(out("continuum_vs_dem_centreline_" + name + ".dat"), centre.str());

    // Streamlines of the continuum, seeded like `plot-data streamlines` seeds the DEM's.
    double max_speed = 0.0;
    for (std::size_t k = 0; k < model.v_x.size(); ++k)
      if (std::isfinite(model.v_x[k]) && std::isfinite(model.v_y[k]))
        max_speed = std::max(max_speed, std::hypot(model.v_x[k], model.v_y[k]));
    const plot::TraceDomain domain = plot::domainOf(model.grid);
    plot::StreamlineSettings s;
    s.step = 0.1 * model.grid.dx;
    s.max_length = 4.0 * (domain.x_max - domain.x_min + domain.y_max - domain.y_min);
    s.min_speed = 1e-3 * max_speed;
    const double seed_y = std::min(domain.y_max, fields.readScalar("flow/free_surface_mean")) - 3.0;
    const double width = domain.x_max - domain.x_min;
    const std::vector<plot::Streamline> lines = plot::traceStreamlines(
        plot::samplerOf(model), domain,
        plot::seedsOnLine({domain.x_min + 0.5 * width / seeds, seed_y}, {domain.x_max - 0.5 * width / seeds, seed_y}, seeds),
        s);
    io::writeTextAtomically(out("streamlines_continuum_" + name + ".dat"), plot::formatStreamlines(lines));

    summary << fmt(d) << "  " << fmt(rate, 5) << "  " << fmt(dem_rate, 5) << " +- " << fmt(dem_se, 2) << "  "
            << fmt(paper, 5) << "  " << fmt(rate / dem_rate, 4) << "  " << fmt(diff.max, 3) << "  " << fmt(diff.mean, 3)
            << "  " << diff.count << "\n";
    const std::string key = "D" + fmt(d);
    command("MassRate" + key, rate, 4);
    command("DemMassRate" + key, dem_rate, 4);
    command("DemMassRate" + key + "Se", dem_se, 2);
    command("MassRateRatio" + key, rate / dem_rate, 3);
    command("MaxRelSpeedDiff" + key, diff.max, 2);
    command("MeanRelSpeedDiff" + key, diff.mean, 2);
  }
  const plot::RelativeDifference all = plot::relativeDifference(all_model, all_reference, all_mask);
  summary << "# over the ROI of every outlet (" << all.count << " points): max |v_c - v_d|/v_d = " << fmt(all.max, 3)
          << ", mean = " << fmt(all.mean, 3) << "\n";
  command("MaxRelSpeedDiff", all.max, 2);
  command("MeanRelSpeedDiff", all.mean, 2);
  io::writeTextAtomically(out("continuum_vs_dem_mass_rate.dat"), rates.str());

  // Inclined flow: the DEM's x-averaged v_x(y - y_base) beside the continuum profile.
  const bool incline_solved = !continuum.hasString("incline/undetermined");
  const std::vector<double> angles = incline_solved ? continuum.readDoubles("incline/angles_deg") : std::vector<double>{};
  const std::vector<double> ys = incline_solved ? continuum.readDoubles("incline/y") : std::vector<double>{};
  const std::vector<double> profiles = incline_solved ? continuum.readDoubles("incline/v_x") : std::vector<double>{};
  if (profiles.size() != angles.size() * ys.size())
    throw std::runtime_error(continuum_path + ": incline/v_x is not [angles, y]");
  summary << "# theta  surface v_x continuum  DEM (top row with data)\n";
  for (const std::string& input : incline_rheology) {
    const io::H5Reader rheology(resolveH5(input));
    const double theta = caseControl(rheology);
    std::size_t a = angles.size();
    for (std::size_t k = 0; k < angles.size(); ++k)
      if (std::fabs(angles[k] - theta) < 1e-9) a = k;
    if (incline_solved && a == angles.size())
      throw std::runtime_error(continuum_path + " has no incline profile at " + fmt(theta) + " deg");
    const Grid2 g = readGrid(rheology);
    const double base = rheology.readScalar("base_height"), surface = rheology.readScalar("free_surface");
    const plot::RowProfile p =
        plot::rowAverage(rheology.readDoubles("mean/v_x"), rheology.readDoubles("stderr/v_x"), g.x.size(), g.y.size());
    std::ostringstream text;
    text << "# DEM: y-y_base v_x v_x_se (x-average of mean/v_x), theta = " << fmt(theta) << ", y_base = " << fmt(base)
         << ", free surface at y-y_base = " << fmt(surface - base) << "\n";
    double dem_top = kNaN;
    for (std::size_t j = 0; j < g.y.size(); ++j) {
      if (!std::isfinite(p.mean[j]) || g.y[j] < base || g.y[j] > surface) continue;
      text << fmt(g.y[j] - base) << " " << fmt(p.mean[j]) << " " << fmt(p.se[j]) << "\n";
      dem_top = p.mean[j];
    }
    text << "\n\n# continuum: y v_x" << (incline_solved ? "" : " (not solved: " + continuum.readString("incline/undetermined") + ")")
         << "\n";
    for (std::size_t k = 0; k < ys.size(); ++k) text << fmt(ys[k]) << " " << fmt(profiles[a * ys.size() + k]) << "\n";
    io::writeTextAtomically(out("continuum_vs_dem_profile_" + caseName(input) + ".dat"), text.str());
    const double model_top = incline_solved ? profiles[a * ys.size() + ys.size() - 1] : kNaN;
    summary << fmt(theta) << "  " << fmt(model_top, 4) << "  " << fmt(dem_top, 4) << "\n";
    command("SurfaceVelocityA" + fmt(theta), model_top, 3);
    command("DemSurfaceVelocityA" + fmt(theta), dem_top, 3);
  }
  io::writeTextAtomically(out("continuum_vs_dem_summary.txt"), summary.str());
  io::writeTextAtomically(cli.get("--macros"), tex.str());
  std::cout << summary.str();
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
    if (entry.is_regular_file() && endsWith(entry.path().string(), ".manifest.json")) paths.push_back(entry.path().string());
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
      {"snapshot", snapshot},         {"map", map},
      {"yz-map", yzMap},              {"streamlines", streamlines},
      {"flow-types", flowTypes},      {"histogram", histogram},
      {"roi-table", roiTable},        {"density-profile", densityProfile},
      {"phi-table", phiTable},        {"macros", macros},
      {"verify", verify},             {"verify-manifests", verifyManifests},
      {"continuum-compare", continuumCompare}};
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cout << kUsage;
    return argc < 2 ? 2 : 0;
  }
  const auto it = commands.find(argv[1]);
  if (it == commands.end()) {
    std::cerr << "error: unknown command \"" << argv[1] << "\"\n" << kUsage;
    return 2;
  }
  try {
    return it->second(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "error: plot-data " << argv[1] << ": " << e.what() << "\n";
    return 1;
  }
}
