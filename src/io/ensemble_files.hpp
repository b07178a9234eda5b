// What coarse-grain reads of a run file (its grid and coarse-graining sums) and writes
// of the ensemble fields (mean, standard error and jackknife replicas per field).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cg/box_grid.hpp"
#include "cg/ensemble.hpp"
#include "io/h5_file.hpp"

namespace io {

// The run's coarse-graining grid, from cg/grid/{x,y,z} and cg/width: x and z periodic,
// y bounded by the base. Throws naming `path` when an axis is empty or not uniform.
cg::BoxGrid runGrid(const H5Reader& run, const std::string& path);
bool sameGrid(const cg::BoxGrid& a, const cg::BoxGrid& b);

// The run's moment sums, n(y) counts, mass rate and window-mean free surface; throws
// when its moment slots or shape differ from this program's.
cg::RunSums readRunSums(const H5Reader& run, const cg::BoxGrid& grid, const std::string& path);

// Bin: 0. Incline: the run's base_height scalar, else incline.base_thickness.
double runBaseHeight(const H5Reader& run, const std::string& system, const nlohmann::json& config,
                     const std::string& path);

void writeEnsembleField(H5Writer& out, const cg::EnsembleField& field, const std::string& name, std::size_t runs);
std::vector<double> centres(const cg::GridAxis& axis);

}  // namespace io
