#include "rheology/error_propagation.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rheology {
namespace {

void checkSize(const std::vector<double>& field, const char* name, std::size_t points,
               std::size_t per_point) {
  if (field.size() != points * per_point) {
    throw std::invalid_argument(std::string("field ") + name + " has " + std::to_string(field.size()) +
                                " values; the grid needs " + std::to_string(points * per_point) + " (" +
                                std::to_string(points) + " points x " + std::to_string(per_point) + ")");
  }
}

Eigen::Matrix3d tensorAt(const std::vector<double>& field, std::size_t point) {
  // Row-major storage, (i, j) at 3 i + j.
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(field.data() + 9 * point);
}

std::vector<std::vector<double>> quantitiesOf(const FieldMaps& maps, const MaterialConstants& constants) {
  const std::size_t points = maps.ny * maps.nx;
  std::vector<std::vector<double>> values(kQuantityNames.size(), std::vector<double>(points));
  for (std::size_t p = 0; p < points; ++p) {
    const LocalRheology r = computeLocalRheology(fieldsAtPoint(maps, p), constants);
    for (std::size_t q = 0; q < kQuantityNames.size(); ++q) values[q][p] = quantityValue(r, q);
  }
  return values;
}

}  // namespace

void checkFieldMaps(const FieldMaps& maps) {
  const std::size_t points = maps.ny * maps.nx;
  if (points == 0) {
    throw std::invalid_argument("field grid is empty: ny = " + std::to_string(maps.ny) +
                                ", nx = " + std::to_string(maps.nx) + " (both must be >= 1)");
  }
  checkSize(maps.velocity, "velocity", points, 3);
  checkSize(maps.velocity_gradient, "grad_v", points, 9);
  checkSize(maps.solid_fraction, "phi", points, 1);
  checkSize(maps.stress, "stress", points, 9);
  checkSize(maps.fluctuation, "fluctuation", points, 9);
}

LocalFields fieldsAtPoint(const FieldMaps& maps, std::size_t point) {
  LocalFields f;
  f.velocity = Eigen::Vector3d(maps.velocity[3 * point], maps.velocity[3 * point + 1],
                               maps.velocity[3 * point + 2]);
  f.velocity_gradient = tensorAt(maps.velocity_gradient, point);
  f.solid_fraction = maps.solid_fraction[point];
  f.stress = tensorAt(maps.stress, point);
  f.fluctuation = tensorAt(maps.fluctuation, point);
  return f;
}

double jackknifeStandardError(const std::vector<double>& replica_values) {
  const std::size_t runs = replica_values.size();
  if (runs < 2) {
    throw std::invalid_argument("jackknife needs num_runs >= 2 replicas, got " + std::to_string(runs));
  }
  double sum = 0.0;
  for (double v : replica_values) {
    if (!std::isfinite(v)) return std::numeric_limits<double>::quiet_NaN();
    sum += v;
  }
  const double average = sum / static_cast<double>(runs);
  double squares = 0.0;
  for (double v : replica_values) squares += (v - average) * (v - average);
  return std::sqrt(static_cast<double>(runs - 1) / static_cast<double>(runs) * squares);
}

QuantityMaps propagateJackknifeErrors(const FieldMaps& ensemble_mean,
                                      const std::vector<FieldMaps>& jackknife_replicas,
                                      const MaterialConstants& constants) {
  checkFieldMaps(ensemble_mean);
  const std::size_t runs = jackknife_replicas.size();
  if (runs < 2) {
    throw std::invalid_argument("num_runs = " + std::to_string(runs) +
                                ": the jackknife needs at least 2 run replicas");
  }
  for (std::size_t r = 0; r < runs; ++r) {
    const FieldMaps& replica = jackknife_replicas[r];
    if (replica.ny != ensemble_mean.ny || replica.nx != ensemble_mean.nx) {
      throw std::invalid_argument("jackknife replica " + std::to_string(r) + " has grid [" +
                                  std::to_string(replica.ny) + ", " + std::to_string(replica.nx) +
                                  "], the mean has [" + std::to_string(ensemble_mean.ny) + ", " +
                                  std::to_string(ensemble_mean.nx) + "]");
    }
    checkFieldMaps(replica);
  }

  QuantityMaps out;
  out.ny = ensemble_mean.ny;
  out.nx = ensemble_mean.nx;
  out.mean = quantitiesOf(ensemble_mean, constants);
  std::vector<std::vector<std::vector<double>>> replica_values;  // [r][q][point]
  replica_values.reserve(runs);
  for (const FieldMaps& replica : jackknife_replicas) replica_values.push_back(quantitiesOf(replica, constants));

  const std::size_t points = out.ny * out.nx;
  out.standard_error.assign(kQuantityNames.size(), std::vector<double>(points));
  std::vector<double> theta(runs);
  for (std::size_t q = 0; q < kQuantityNames.size(); ++q) {
    for (std::size_t p = 0; p < points; ++p) {
      for (std::size_t r = 0; r < runs; ++r) theta[r] = replica_values[r][q][p];
      out.standard_error[q][p] = jackknifeStandardError(theta);
    }
  }
  return out;
}

}  // namespace rheology
