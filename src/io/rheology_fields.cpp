#include "io/rheology_fields.hpp"

#include <stdexcept>

namespace io {

namespace {

std::string shapeText(const Shape& shape) {
  std::string s = "[";
  for (std::size_t k = 0; k < shape.size(); ++k) s += (k ? ", " : "") + std::to_string(shape[k]);
  return s + "]";
}

// Reads mean/<name> (shape [ny, nx, per...]) and jackknife/<name> ([R, ny, nx, per...]).
struct FieldArrays {
  std::vector<double> mean;
  std::vector<double> replicas;
};

FieldArrays readField(const H5Reader& in, const std::string& path, const std::string& name,
                      Shape point_shape, std::size_t runs) {
  FieldArrays f;
  Shape shape;
  f.mean = in.readDoubles("mean/" + name, &shape);
  if (shape != point_shape)
    throw std::runtime_error(path + ": mean/" + name + " has shape " + shapeText(shape) + ", expected " +
                             shapeText(point_shape));
  f.replicas = in.readDoubles("jackknife/" + name, &shape);
  point_shape.insert(point_shape.begin(), runs);
  if (shape != point_shape)
    throw std::runtime_error(path + ": jackknife/" + name + " has shape " + shapeText(shape) + ", expected " +
                             shapeText(point_shape) + " (num_runs first)");
  return f;
}

std::vector<double> slice(const std::vector<double>& all, std::size_t replica, std::size_t per_replica) {
  return {all.begin() + replica * per_replica, all.begin() + (replica + 1) * per_replica};
}

}  // namespace

EnsembleFieldMaps readEnsembleFieldMaps(const H5Reader& in, const std::string& path, std::size_t ny, std::size_t nx,
                          std::size_t runs) {
  const FieldArrays velocity = readField(in, path, "velocity", {ny, nx, 3}, runs);
  const FieldArrays grad_v = readField(in, path, "grad_v", {ny, nx, 3, 3}, runs);
  const FieldArrays phi = readField(in, path, "phi", {ny, nx}, runs);
  const FieldArrays stress = readField(in, path, "stress", {ny, nx, 3, 3}, runs);
  const FieldArrays fluctuation = readField(in, path, "fluctuation", {ny, nx, 3, 3}, runs);
  EnsembleFieldMaps c;
  c.mean = {ny, nx, velocity.mean, grad_v.mean, phi.mean, stress.mean, fluctuation.mean};
  const std::size_t points = ny * nx;
  for (std::size_t r = 0; r < runs; ++r) {
    c.replicas.push_back({ny, nx, slice(velocity.replicas, r, 3 * points), slice(grad_v.replicas, r, 9 * points),
                          slice(phi.replicas, r, points), slice(stress.replicas, r, 9 * points),
                          slice(fluctuation.replicas, r, 9 * points)});
  }
  return c;
}

}  // namespace io
