// Standard errors of the derived quantities by the jackknife over runs (doc/DESIGN.md Sec. 4
// ensemble rule; fields.h5 jackknife/F replicas). Each derived quantity theta is
// computed from the full-ensemble fields (the reported mean) and from each of the R
// leave-one-run-out replicas theta_r; then
//   SE^2 = (R - 1)/R * sum_r (theta_r - theta_bar)^2,  theta_bar = (1/R) sum_r theta_r.
// This carries the run-to-run scatter through any nonlinear quantity (mu, eta, psi...)
// without linearising it by hand.
#pragma once
#include <cstddef>
#include <vector>

#include "rheology/local_rheology.hpp"

namespace rheology {

// The z-averaged fields of one ensemble estimate on a grid [ny, nx], row-major with
// the last index fastest, as in fields.h5 (mean/F or one replica of jackknife/F).
struct FieldMaps {
  std::size_t ny = 0;
  std::size_t nx = 0;
  std::vector<double> velocity;           // [ny, nx, 3]
  std::vector<double> velocity_gradient;  // [ny, nx, 3, 3], dv_i/dx_j
  std::vector<double> solid_fraction;     // [ny, nx]
  std::vector<double> stress;             // [ny, nx, 3, 3], compressive-positive
  std::vector<double> fluctuation;        // [ny, nx, 3, 3], <C_i C_j>
};

// Throws std::invalid_argument naming the field whose size does not fit [ny, nx, ...].
void checkFieldMaps(const FieldMaps& maps);
// point = j * nx + i for the grid point (y_j, x_i).
LocalFields fieldsAtPoint(const FieldMaps& maps, std::size_t point);

// SE from the leave-one-out replica values; NaN if any replica is not finite.
// Throws std::invalid_argument for fewer than 2 replicas.
double jackknifeStandardError(const std::vector<double>& replica_values);

// mean[q][point] and standard_error[q][point] for q over kQuantityNames.
struct QuantityMaps {
  std::size_t ny = 0;
  std::size_t nx = 0;
  std::vector<std::vector<double>> mean;
  std::vector<std::vector<double>> standard_error;
};

// Every replica must have the grid of ensemble_mean; at least 2 replicas.
QuantityMaps propagateJackknifeErrors(const FieldMaps& ensemble_mean,
                                      const std::vector<FieldMaps>& jackknife_replicas,
                                      const MaterialConstants& constants);

}  // namespace rheology
