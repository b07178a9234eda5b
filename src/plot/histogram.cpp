#include "plot/histogram.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace plot {

Distribution normalisedDistribution(const std::vector<double>& values, const std::vector<std::int64_t>& mask,
                                    const HistogramRange& range) {
  if (!(range.upper > range.lower) || range.bins == 0)
    throw std::invalid_argument("histogram range [" + std::to_string(range.lower) + ", " +
                                std::to_string(range.upper) + ") with bins = " + std::to_string(range.bins) +
                                ": need upper > lower and bins >= 1");
  if (!mask.empty() && mask.size() != values.size())
    throw std::invalid_argument("histogram mask has " + std::to_string(mask.size()) + " entries for " +
                                std::to_string(values.size()) + " values: sizes must match");
  Distribution f;
  f.bin_width = (range.upper - range.lower) / static_cast<double>(range.bins);
  std::vector<std::size_t> counts(range.bins, 0);
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!mask.empty() && mask[k] == 0) continue;
    const double q = values[k];
    if (!std::isfinite(q)) {
      ++f.not_finite;
    } else if (q < range.lower || q > range.upper) {
      ++f.out_of_range;
    } else {
      const std::size_t bin = std::min(range.bins - 1, static_cast<std::size_t>((q - range.lower) / f.bin_width));
      ++counts[bin];
      ++f.counted;
    }
  }
  for (std::size_t b = 0; b < range.bins; ++b) {
    f.bin_centres.push_back(range.lower + (static_cast<double>(b) + 0.5) * f.bin_width);
    f.density.push_back(f.counted ? static_cast<double>(counts[b]) / (static_cast<double>(f.counted) * f.bin_width)
                                  : 0.0);
  }
  return f;
}

std::string formatDistribution(const Distribution& f, const std::string& quantity) {
  std::ostringstream text;
  text.precision(8);
  text << "# " << quantity << " f(" << quantity << ")  N = " << f.counted << ", out of range " << f.out_of_range
       << ", not finite " << f.not_finite << "\n";
  for (std::size_t b = 0; b < f.density.size(); ++b) text << f.bin_centres[b] << " " << f.density[b] << "\n";
  return text.str();
}

}  // namespace plot
