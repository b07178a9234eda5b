#include "io/ensemble_files.hpp"

#include <cmath>
#include <stdexcept>

#include "cg/moments.hpp"

namespace io {

namespace {

// An axis of box centres as stored in cg/grid/<a>: lo = x_0 - h/2, h = x_1 - x_0.
cg::GridAxis axisFromCentres(const std::vector<double>& centres, double width, bool periodic,
                             const std::string& what) {
  if (centres.empty()) throw std::runtime_error(what + " is empty, need >= 1 box centre");
  const double h = centres.size() > 1 ? centres[1] - centres[0] : width;
  for (std::size_t k = 1; k < centres.size(); ++k)
    if (std::abs(centres[k] - centres[k - 1] - h) > 1e-9 * std::max(1.0, std::abs(h)))
      throw std::runtime_error(what + " is not uniformly spaced (step " +
                               std::to_string(centres[k] - centres[k - 1]) + " at " +
                               std::to_string(k) + ", first step " + std::to_string(h) + ")");
  return {centres[0] - 0.5 * h, centres.size(), h, width, periodic};
}

}  // namespace

// x and z are periodic in both systems, y is bounded by the base (agreed grid convention).
cg::BoxGrid runGrid(const H5Reader& run, const std::string& path) {
  const double w = run.readScalar("cg/width");
  return cg::BoxGrid(axisFromCentres(run.readDoubles("cg/grid/x"), w, true, path + " cg/grid/x"),
                     axisFromCentres(run.readDoubles("cg/grid/y"), w, false, path + " cg/grid/y"),
                     axisFromCentres(run.readDoubles("cg/grid/z"), w, true, path + " cg/grid/z"));
}

bool sameGrid(const cg::BoxGrid& a, const cg::BoxGrid& b) {
  for (int k = 0; k < 3; ++k) {
    const cg::GridAxis &p = a.axis(k), &q = b.axis(k);
    if (p.count != q.count || p.lo != q.lo || p.spacing != q.spacing || p.width != q.width)
      return false;
  }
  return true;
}

cg::RunSums readRunSums(const H5Reader& run, const cg::BoxGrid& grid, const std::string& path) {
  const std::string names = run.readString("cg_moment_names");
  if (nlohmann::json::parse(names) != nlohmann::json(cg::momentNames()))
    throw std::runtime_error(path + ": cg_moment_names " + names +
                             " differ from this program's moment slots");
  cg::RunSums sums;
  Shape shape;
  sums.moments = run.readDoubles("cg/moments", &shape);
  const Shape expected = {grid.z().count, grid.y().count, grid.x().count, cg::moment::kPerBox};
  if (shape != expected)
    throw std::runtime_error(path + ": cg/moments has shape " + nlohmann::json(shape).dump() +
                             ", the grid needs " + nlohmann::json(expected).dump());
  sums.samples = run.readScalar("cg/samples");
  sums.profile_edges = run.readDoubles("profile/y_edges");
  sums.profile_counts = run.readDoubles("profile/counts");
  sums.mass_rate = run.readScalar("flow/mass_rate");
  sums.free_surface =
      cg::windowAverage(run.readDoubles("flow/time"), run.readDoubles("flow/free_surface"),
                        run.readScalar("flow/window_start"), run.readScalar("flow/window_end"));
  return sums;
}

// Bin: the base is y = 0. Incline: the run's "base_height" scalar if it wrote one,
// else the bumpy base's thickness from the config (its slice starts at y = 0).
double runBaseHeight(const H5Reader& run, const std::string& system, const nlohmann::json& config,
                    const std::string& path) {
  if (run.has("base_height")) return run.readScalar("base_height");
  if (system == "bin") return 0.0;
  if (config.contains("incline") && config["incline"].contains("base_thickness"))
    return config["incline"]["base_thickness"].get<double>();
  throw std::runtime_error(path + ": system " + system +
                           " without a base_height scalar or incline.base_thickness in its config");
}

void writeEnsembleField(H5Writer& out, const cg::EnsembleField& f, const std::string& name,
                        std::size_t runs) {
  out.writeDoubles("mean/" + name, f.mean, f.shape);
  out.writeDoubles("stderr/" + name, f.standard_error, f.shape);
  Shape replica_shape = {runs};
  replica_shape.insert(replica_shape.end(), f.shape.begin(), f.shape.end());
  out.writeDoubles("jackknife/" + name, f.replicas, replica_shape);
}

std::vector<double> centres(const cg::GridAxis& g) {
  std::vector<double> x(g.count);
  for (std::size_t k = 0; k < g.count; ++k) x[k] = g.centre(k);
  return x;
}

}  // namespace io
