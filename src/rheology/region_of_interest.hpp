// Free surface and region of interest (paper Sec. III.A and III.C; doc/DESIGN.md Sec. 4 and 5).
//
// Free surface, from the fields: the x-averaged solid fraction profile
// phi_bar(y_j) = (1/n_x) sum_i phi(y_j, x_i) (finite values only) has its bulk value
// phi_bulk = max_j phi_bar(y_j). Scanning up from the row of that maximum, the free
// surface is the height where phi_bar first falls below phi_bulk/2, linearly
// interpolated between the two box centres around the crossing. Starting at the
// maximum (not at the base) skips the rows inside or below a bumpy base, where the
// flowing particles' phi is low. Half the bulk value is the middle of the dense-dilute
// transition, so the result does not depend on the small phi of reinserted particles
// falling through the air above the bed.
//
// Mask: a point (x, y) is inside when  y > base + base_clearance  and
// y < free_surface - surface_clearance. Paper defaults: bin 5 and 9, incline 5 and 6.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rheology {

enum class FlowSystem { kBin, kIncline };

// "bin" or "incline"; anything else throws std::invalid_argument naming the value.
FlowSystem parseFlowSystem(const std::string& name);

struct RegionOfInterestSettings {
  double base_clearance = 5.0;     // distance kept above the base (d)
  double surface_clearance = 9.0;  // distance kept below the free surface (d)
};

// bin: {5, 9}; incline: {5, 6}.
RegionOfInterestSettings defaultRegionOfInterest(FlowSystem system);

// heights: box centres y_j [ny], increasing; solid_fraction: phi [ny, nx] row-major.
// Throws std::runtime_error if phi never falls below half its bulk value on the grid.
double locateFreeSurface(const std::vector<double>& heights, const std::vector<double>& solid_fraction,
                         std::size_t nx);

// 1 inside, 0 outside, [ny, nx] row-major. Throws std::invalid_argument for negative
// clearances.
std::vector<std::int64_t> regionOfInterestMask(const std::vector<double>& heights, std::size_t nx,
                                               double base_height, double free_surface,
                                               const RegionOfInterestSettings& settings);

}  // namespace rheology
