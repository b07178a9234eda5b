// The trend of a scatter figure's cloud (mu(I), Fig. 7; phi(I), Fig. 13): the points split
// into bins equal in log x between the smallest and the largest x, and per bin the plain mean
// of y with its standard error s/sqrt(n) (s the sample standard deviation of the bin's y).
// Presentation only: no fit reads it.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace plot {

struct BinnedMean {
  double x_lower = 0.0, x_upper = 0.0;  // the bin's edges
  double x_mean = 0.0;                  // mean x of its points (where the mean is drawn)
  double y_mean = 0.0, y_se = 0.0;      // mean y and its standard error
  std::size_t count = 0;
};

// Points with finite, positive x and finite y go in `bins` bins equal in log x over
// [min x, max x] (the largest x in the last bin); bins with fewer than min_count (>= 2)
// points are left out. Throws std::invalid_argument for sizes that differ, bins = 0 or
// min_count < 2. All x equal: one bin.
std::vector<BinnedMean> binnedMeansLogX(const std::vector<double>& x, const std::vector<double>& y, std::size_t bins,
                                        std::size_t min_count = 2);

// gnuplot text: a header, then "x_mean y_mean y_se n x_lower x_upper" per bin.
std::string formatBinnedMeans(const std::vector<BinnedMean>& means, const std::string& x_name,
                              const std::string& y_name);

}  // namespace plot
