#include "plot/figure_data.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "io/number_text.hpp"
#include "plot/report_inputs.hpp"

namespace plot {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using io::formatNumber;

std::size_t columnNearestZero(const std::vector<double>& xs) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < xs.size(); ++i)
    if (std::fabs(xs[i]) < std::fabs(xs[best])) best = i;
  return best;
}
}  // namespace

Grid2 readGrid(const io::H5Reader& in) { return {in.readDoubles("grid/x"), in.readDoubles("grid/y")}; }

double uniformSpacing(const std::vector<double>& centres, const std::string& what) {
  if (centres.size() < 2) throw std::runtime_error(what + " has " + std::to_string(centres.size()) + " points: need >= 2");
  return centres[1] - centres[0];
}

std::string formatMap(const std::vector<double>& xs, const std::vector<double>& ys, const std::vector<double>& values,
                      const std::string& header) {
  std::ostringstream text;
  text << "# " << header << "\n";
  for (std::size_t j = 0; j < ys.size(); ++j) {
    for (std::size_t i = 0; i < xs.size(); ++i)
      text << formatNumber(xs[i]) << " " << formatNumber(ys[j]) << " " << formatNumber(values[j * xs.size() + i]) << "\n";
    text << "\n";
  }
  return text.str();
}

std::string snapshotText(const std::string& path) {
  const io::H5Reader in(path);
  const std::vector<double> r = in.readDoubles("final/position"), v = in.readDoubles("final/velocity");
  const std::vector<std::int64_t> reinserted = in.readInts("final/reinserted"), active = in.readInts("final/active"),
                                  fixed = in.readInts("final/fixed");
  const std::size_t n = active.size();
  if (r.size() != 3 * n || v.size() != 3 * n || reinserted.size() != n || fixed.size() != n)
    throw std::runtime_error(path + ": final/ arrays disagree in length");
  std::ostringstream text;
  text << "# x y z speed reinserted fixed  (" << in.readString("system") << ", t = "
       << formatNumber(in.readScalar("final/time")) << ")\n";
  for (std::size_t k = 0; k < n; ++k) {
    if (!active[k] && !fixed[k]) continue;
    const double speed = std::sqrt(v[3 * k] * v[3 * k] + v[3 * k + 1] * v[3 * k + 1] + v[3 * k + 2] * v[3 * k + 2]);
    text << formatNumber(r[3 * k], 6) << " " << formatNumber(r[3 * k + 1], 6) << " " << formatNumber(r[3 * k + 2], 6)
         << " " << formatNumber(speed, 6) << " " << reinserted[k] << " " << fixed[k] << "\n";
  }
  return text.str();
}

std::string quantityMapText(const std::string& path, const std::string& q, bool roi_only) {
  const io::H5Reader in(path);
  if (!in.has("mean/" + q)) throw std::runtime_error(path + " has no dataset mean/" + q);
  std::vector<double> values = in.readDoubles("mean/" + q);
  const Grid2 g = readGrid(in);
  if (values.size() != g.x.size() * g.y.size()) throw std::runtime_error(path + ": mean/" + q + " is not [ny, nx]");
  if (roi_only) {
    const std::vector<std::int64_t> roi = in.readInts("roi");
    for (std::size_t k = 0; k < values.size(); ++k)
      if (roi[k] != 1) values[k] = kNaN;
  }
  return formatMap(g.x, g.y, values, "x y " + q + "  (" + path + ")");
}

std::string roiExtentText(const std::string& path) {
  const io::H5Reader in(path);
  const Grid2 g = readGrid(in);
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
  return "# region of interest of " + path + "\nroi_x_min = " + formatNumber(x_min - hx) +
         "\nroi_x_max = " + formatNumber(x_max + hx) + "\nroi_y_min = " + formatNumber(y_min - hy) +
         "\nroi_y_max = " + formatNumber(y_max + hy) + "\nfree_surface = " + formatNumber(in.readScalar("free_surface")) +
         "\n";
}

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

std::string yzSpeedMapText(const std::string& path) {
  const YzVelocity f = readYzVelocity(path);
  std::vector<double> speed;
  for (std::size_t k = 0; k < f.v_x.size(); ++k)
    speed.push_back(std::sqrt(f.v_x[k] * f.v_x[k] + f.v_y[k] * f.v_y[k] + f.v_z[k] * f.v_z[k]));
  return formatMap(f.z, f.y, speed, "z y |v| at x = " + formatNumber(f.x));
}

GriddedVelocity planeVelocity(const std::string& path, const std::string& plane) {
  GriddedVelocity field;
  std::vector<double> horizontal, ys;
  if (plane == "xy") {
    const io::H5Reader in(path);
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
  return field;
}

std::vector<Streamline> seededStreamlines(const GriddedVelocity& field, double seed_y, std::size_t seeds, double step) {
  double max_speed = 0.0;
  for (std::size_t k = 0; k < field.v_x.size(); ++k)
    if (std::isfinite(field.v_x[k]) && std::isfinite(field.v_y[k]))
      max_speed = std::max(max_speed, std::hypot(field.v_x[k], field.v_y[k]));
  StreamlineSettings s;
  s.step = step > 0.0 ? step : 0.1 * field.grid.dx;
  s.max_length = 4.0 * (field.grid.nx * field.grid.dx + field.grid.ny * field.grid.dy);
  s.min_speed = 1e-3 * max_speed;
  const TraceDomain domain = domainOf(field.grid);
  const double width = domain.x_max - domain.x_min;
  const std::vector<Point2> seed_points =
      seedsOnLine({domain.x_min + 0.5 * width / seeds, seed_y}, {domain.x_max - 0.5 * width / seeds, seed_y}, seeds);
  return traceStreamlines(samplerOf(field), domain, seed_points, s);
}

std::string roiTableText(const std::vector<std::string>& paths, const std::vector<std::string>& qs,
                         const std::vector<std::pair<std::string, double>>& filters) {
  std::ostringstream text;
  text << "#";
  for (const std::string& q : qs) text << " " << q << " " << q << "_se";
  text << " case\n";
  bool first = true;
  for (const std::string& path : paths) {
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
    text << "# case " << formatNumber(control) << "  (" << path << ")\n";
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
        text << (c ? " " : "") << formatNumber(data[qs[c]].first[k]) << " " << formatNumber(data[qs[c]].second[k]);
      text << " " << formatNumber(control) << "\n";
    }
  }
  return text.str();
}

std::string densityProfileText(const std::string& path) {
  const io::H5Reader in(path);
  const std::vector<double> y = in.readDoubles("profile/y"), n = in.readDoubles("profile/number_density_mean"),
                            se = in.readDoubles("profile/number_density_stderr");
  const double base = in.readScalar("base_height");
  std::ostringstream text;
  text << "# y-y_base n n_se  (base at y = " << formatNumber(base) << ")\n";
  for (std::size_t k = 0; k < y.size(); ++k)
    text << formatNumber(y[k] - base) << " " << formatNumber(n[k]) << " " << formatNumber(se[k]) << "\n";
  return text.str();
}

}  // namespace plot
