// A continuum solution set beside the DEM fields it models (doc/DESIGN.md Sec. 10, the continuum figure):
// the continuum velocity resampled onto the DEM grid by bilinear interpolation between its
// nodes (periodic in x, as the DEM boxes are), the relative difference of two speed maps
// over a mask, |v_c - v_d| / |v_d|, and the x-average of a map as a profile in y.
#pragma once
#include <cstdint>
#include <vector>

#include "plot/streamlines.hpp"

namespace plot {

// The velocity of a field at the nodes xs x ys (row-major [ny, nx], x fastest), NaN where
// the field is undefined: outside its node rows in y (x wraps when the field is periodic)
// or next to a NaN node. speed = |(v_x, v_y)|.
struct ResampledVelocity {
  std::vector<double> v_x, v_y, speed;
};
ResampledVelocity resampleVelocity(const GriddedVelocity& field, const std::vector<double>& xs,
                                   const std::vector<double>& ys);

// Over the points with mask != 0 (empty mask = all) where both values are finite and the
// reference is nonzero: max, mean and median of |model - reference| / |reference|.
struct RelativeDifference {
  double max = 0.0, mean = 0.0, median = 0.0;  // NaN when count = 0
  std::size_t count = 0;
};
// Throws std::invalid_argument if the sizes disagree.
RelativeDifference relativeDifference(const std::vector<double>& model, const std::vector<double>& reference,
                                      const std::vector<std::int64_t>& mask);

// Row means of a [ny, nx] map over its finite values (NaN for a row with none), and the
// standard error of each mean from per-point standard errors, sqrt(sum se^2) / n (points
// taken as independent). se may be empty (then the returned se is empty).
struct RowProfile {
  std::vector<double> mean, se;
  std::vector<std::size_t> count;
};
RowProfile rowAverage(const std::vector<double>& values, const std::vector<double>& se, std::size_t nx,
                      std::size_t ny);

// A model profile v_m(y_m) against a reference v_r(y_r) at the reference heights within
// [y_low, y_high], the model interpolated linearly (points outside its heights or with
// a non-finite value are skipped): max and mean |v_m - v_r| / |v_r|.
RelativeDifference profileDifference(const std::vector<double>& y_model, const std::vector<double>& v_model,
                                     const std::vector<double>& y_reference, const std::vector<double>& v_reference,
                                     double y_low, double y_high);

}  // namespace plot
