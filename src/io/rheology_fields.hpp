// What the transform reads of a fields file (coarse-grain's output): the mean fields
// and each jackknife replica as rheology::FieldMaps.
#pragma once
#include <string>
#include <vector>

#include "io/h5_file.hpp"
#include "rheology/error_propagation.hpp"

namespace io {

struct EnsembleFieldMaps {
  rheology::FieldMaps mean;
  std::vector<rheology::FieldMaps> replicas;  // one per delete-one-run estimate
};

// mean/F [ny, nx, ...] and jackknife/F [runs, ny, nx, ...] of the velocity, grad_v, phi,
// stress and fluctuation fields; throws naming `path` and the field whose shape differs.
EnsembleFieldMaps readEnsembleFieldMaps(const H5Reader& in, const std::string& path, std::size_t ny, std::size_t nx,
                                        std::size_t runs);

}  // namespace io
