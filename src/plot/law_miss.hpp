// How far a fitted law misses each case's own points, read from the fit stage's points
// ("x y se case") and residuals ("x (y - f)/se case") files, row by row: per case, the
// weighted mean of (y - f)/f with weights (f/se)^2. On the incline such misses of 1/eta_hat
// and of P_y'/P move the layer by continuum::surfaceVelocityFactor, about 12 r each.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace plot {

struct CaseMiss {
  double control = 0.0;        // the case column (theta or D_o)
  std::size_t points = 0;
  double relative_miss = 0.0;  // weighted mean of (y - f)/f, weights (f/se)^2: the data over the law, minus 1
};

// Throws std::runtime_error naming the file when a row is malformed or the two files'
// rows do not pair (same count, same x and case).
std::vector<CaseMiss> lawMissByCase(const std::string& points_file, const std::string& residuals_file);

}  // namespace plot
