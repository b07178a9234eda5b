#include "rheology/region_of_interest.hpp"

#include <cmath>
#include <stdexcept>

namespace rheology {

FlowSystem parseFlowSystem(const std::string& name) {
  if (name == "bin") return FlowSystem::kBin;
  if (name == "incline") return FlowSystem::kIncline;
  throw std::invalid_argument("system = \"" + name + "\": allowed values are \"bin\" and \"incline\"");
}

RegionOfInterestSettings defaultRegionOfInterest(FlowSystem system) {
  return system == FlowSystem::kBin ? RegionOfInterestSettings{5.0, 9.0} : RegionOfInterestSettings{5.0, 6.0};
}

double locateFreeSurface(const std::vector<double>& heights, const std::vector<double>& solid_fraction,
                         std::size_t nx) {
  const std::size_t ny = heights.size();
  if (nx == 0 || ny < 2 || solid_fraction.size() != ny * nx) {
    throw std::invalid_argument("free surface: phi has " + std::to_string(solid_fraction.size()) +
                                " values for ny = " + std::to_string(ny) + ", nx = " + std::to_string(nx) +
                                " (needs ny >= 2, nx >= 1 and ny * nx values)");
  }
  std::vector<double> profile(ny, 0.0);
  for (std::size_t j = 0; j < ny; ++j) {
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < nx; ++i) {
      const double phi = solid_fraction[j * nx + i];
      if (std::isfinite(phi)) {
        sum += phi;
        ++count;
      }
    }
    profile[j] = count > 0 ? sum / static_cast<double>(count) : 0.0;
  }
  std::size_t densest = 0;
  for (std::size_t j = 1; j < ny; ++j) {
    if (profile[j] > profile[densest]) densest = j;
  }
  const double half = 0.5 * profile[densest];
  if (!(half > 0.0)) throw std::runtime_error("free surface: phi is zero everywhere on the grid");
  for (std::size_t j = densest + 1; j < ny; ++j) {
    if (profile[j] < half) {
      const double fraction = (half - profile[j - 1]) / (profile[j] - profile[j - 1]);
      return heights[j - 1] + fraction * (heights[j] - heights[j - 1]);
    }
  }
  throw std::runtime_error("free surface: x-averaged phi stays above half its bulk value " +
                           std::to_string(half) + " up to the top of the grid y = " +
                           std::to_string(heights.back()) + "; extend the grid above the free surface");
}

std::vector<std::int64_t> regionOfInterestMask(const std::vector<double>& heights, std::size_t nx,
                                               double base_height, double free_surface,
                                               const RegionOfInterestSettings& settings) {
  if (!(settings.base_clearance >= 0.0)) {
    throw std::invalid_argument("roi base_clearance = " + std::to_string(settings.base_clearance) +
                                ": must be >= 0");
  }
  if (!(settings.surface_clearance >= 0.0)) {
    throw std::invalid_argument("roi surface_clearance = " + std::to_string(settings.surface_clearance) +
                                ": must be >= 0");
  }
  const double lower = base_height + settings.base_clearance;
  const double upper = free_surface - settings.surface_clearance;
  std::vector<std::int64_t> mask(heights.size() * nx, 0);
  for (std::size_t j = 0; j < heights.size(); ++j) {
    const bool inside = heights[j] > lower && heights[j] < upper;
    for (std::size_t i = 0; i < nx; ++i) mask[j * nx + i] = inside ? 1 : 0;
  }
  return mask;
}

}  // namespace rheology
