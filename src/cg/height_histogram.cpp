#include "cg/height_histogram.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cg {

HeightHistogram::HeightHistogram(double y_lo, double y_hi, double bin_width)
    : y_lo_(y_lo), bin_width_(bin_width) {
  if (!(y_hi > y_lo) || !std::isfinite(y_lo) || !std::isfinite(y_hi))
    throw std::invalid_argument("height histogram: y_hi = " + std::to_string(y_hi) +
                                " must be finite and above y_lo = " + std::to_string(y_lo));
  if (!(bin_width > 0.0) || bin_width > y_hi - y_lo)
    throw std::invalid_argument("height histogram: bin_width = " + std::to_string(bin_width) +
                                ", must be in (0, " + std::to_string(y_hi - y_lo) + "]");
  const auto bins = static_cast<std::size_t>(std::ceil((y_hi - y_lo) / bin_width - 1e-9));
  counts_.assign(bins, 0.0);
  edges_.resize(bins + 1);
  for (std::size_t k = 0; k <= bins; ++k) edges_[k] = y_lo + static_cast<double>(k) * bin_width;
}

void HeightHistogram::addHeights(std::size_t n, const double* y, const std::uint8_t* include) {
  for (std::size_t j = 0; j < n; ++j) {
    if (include && !include[j]) continue;
    const double cell = std::floor((y[j] - y_lo_) / bin_width_);
    if (!(cell >= 0.0) || cell >= static_cast<double>(counts_.size())) continue;
    counts_[static_cast<std::size_t>(cell)] += 1.0;
  }
}

std::vector<double> numberDensityProfile(const std::vector<double>& edges,
                                         const std::vector<double>& counts, double samples,
                                         double area) {
  if (edges.size() != counts.size() + 1)
    throw std::invalid_argument("number density profile: " + std::to_string(edges.size()) +
                                " edges for " + std::to_string(counts.size()) +
                                " bins, need bins + 1");
  if (!(samples > 0.0) || !(area > 0.0))
    throw std::invalid_argument("number density profile: samples = " + std::to_string(samples) +
                                ", area = " + std::to_string(area) + ", both must be > 0");
  std::vector<double> n(counts.size());
  for (std::size_t k = 0; k < counts.size(); ++k)
    n[k] = counts[k] / (samples * (edges[k + 1] - edges[k]) * area);
  return n;
}

void HeightHistogram::restore(std::vector<double> counts, std::size_t samples) {
  if (counts.size() != counts_.size())
    throw std::invalid_argument("height histogram restore: " + std::to_string(counts.size()) + " bins for " +
                                std::to_string(counts_.size()));
  counts_ = std::move(counts);
  samples_ = samples;
}

}  // namespace cg
