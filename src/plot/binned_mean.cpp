#include "plot/binned_mean.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "io/number_text.hpp"

namespace plot {

std::vector<BinnedMean> binnedMeansLogX(const std::vector<double>& x, const std::vector<double>& y, std::size_t bins,
                                        std::size_t min_count) {
  if (x.size() != y.size())
    throw std::invalid_argument("binned mean: " + std::to_string(x.size()) + " x values but " +
                                std::to_string(y.size()) + " y values");
  if (bins == 0) throw std::invalid_argument("binned mean: bins must be >= 1");
  if (min_count < 2) throw std::invalid_argument("binned mean: min_count must be >= 2 (a standard error needs 2 points)");
  std::vector<std::size_t> used;
  double log_lo = INFINITY, log_hi = -INFINITY;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!(x[k] > 0.0) || !std::isfinite(x[k]) || !std::isfinite(y[k])) continue;
    used.push_back(k);
    log_lo = std::min(log_lo, std::log(x[k]));
    log_hi = std::max(log_hi, std::log(x[k]));
  }
  if (used.empty()) return {};
  const std::size_t n_bins = log_hi > log_lo ? bins : 1;
  const double width = log_hi > log_lo ? (log_hi - log_lo) / static_cast<double>(n_bins) : 1.0;
  std::vector<std::vector<std::size_t>> members(n_bins);
  for (std::size_t k : used) {
    const double t = (std::log(x[k]) - log_lo) / width;
    members[std::min(n_bins - 1, static_cast<std::size_t>(std::max(0.0, t)))].push_back(k);
  }
  std::vector<BinnedMean> out;
  for (std::size_t b = 0; b < n_bins; ++b) {
    const std::vector<std::size_t>& m = members[b];
    if (m.size() < min_count) continue;
    BinnedMean mean;
    mean.count = m.size();
    mean.x_lower = n_bins == 1 ? std::exp(log_lo) : std::exp(log_lo + width * static_cast<double>(b));
    mean.x_upper = n_bins == 1 ? std::exp(log_hi) : std::exp(log_lo + width * static_cast<double>(b + 1));
    double sx = 0.0, sy = 0.0;
    for (std::size_t k : m) {
      sx += x[k];
      sy += y[k];
    }
    const double n = static_cast<double>(m.size());
    mean.x_mean = sx / n;
    mean.y_mean = sy / n;
    double ss = 0.0;
    for (std::size_t k : m) ss += (y[k] - mean.y_mean) * (y[k] - mean.y_mean);
    mean.y_se = std::sqrt(ss / (n - 1.0) / n);
    out.push_back(mean);
  }
  return out;
}

std::string formatBinnedMeans(const std::vector<BinnedMean>& means, const std::string& x_name,
                              const std::string& y_name) {
  std::ostringstream text;
  text << "# " << x_name << "_mean " << y_name << "_mean " << y_name << "_se n " << x_name << "_lower " << x_name
       << "_upper  (bins equal in log " << x_name << "; mean and standard error of the points in each)\n";
  for (const BinnedMean& m : means)
    text << io::formatNumber(m.x_mean) << " " << io::formatNumber(m.y_mean) << " " << io::formatNumber(m.y_se) << " "
         << m.count << " " << io::formatNumber(m.x_lower) << " " << io::formatNumber(m.x_upper) << "\n";
  return text.str();
}

}  // namespace plot
