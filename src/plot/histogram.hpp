// The normalised distribution f(q) of a field over the region of interest, for
// f(eps) (Fig. 3) and f(alpha) (Fig. 4): with N values in range and n_k of them in
// bin k of width dq, f_k = n_k / (N dq), so that sum_k f_k dq = 1 (doc/DESIGN.md Sec. 8).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace plot {

struct HistogramRange {
  double lower = 0.0;  // bins cover [lower, upper); a value equal to upper goes in the last bin
  double upper = 1.0;
  std::size_t bins = 20;
};

struct Distribution {
  std::vector<double> bin_centres;
  std::vector<double> density;  // f_k, integral 1 (all zeros when no value is in range)
  double bin_width = 0.0;
  std::size_t counted = 0;        // N: finite values in the mask and in range
  std::size_t out_of_range = 0;   // finite, in the mask, outside [lower, upper]
  std::size_t not_finite = 0;     // NaN or infinite, in the mask
};

// mask: empty = every value; else one entry per value, nonzero = included.
// Throws std::invalid_argument naming the field for a bad range or mask size.
Distribution normalisedDistribution(const std::vector<double>& values, const std::vector<std::int64_t>& mask,
                                    const HistogramRange& range);

// gnuplot text: "# q f(q)" then one "centre density" line per bin.
std::string formatDistribution(const Distribution& f, const std::string& quantity);

}  // namespace plot
