// Synthetic observations for the fit tests: y_k = f(x_k; truth) + N(0, se_k) with
// se_k = relative_noise * |f(x_k; truth)|, from a seeded std::mt19937_64.
#pragma once
#include <cmath>
#include <random>
#include <vector>

#include "fit/least_squares.hpp"

namespace fit_test {

template <class Model>
std::vector<fit::DataPoint> noisyPoints(const Model& model, const std::vector<double>& truth,
                                        const std::vector<double>& xs,
                                        const std::vector<int>& groups, double relative_noise,
                                        std::mt19937_64& rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<fit::DataPoint> points;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    const int group = groups.empty() ? 0 : groups[k];
    const double exact = model(truth.data(), xs[k], group);
    const double se = relative_noise * std::fabs(exact);
    points.push_back({xs[k], exact + se * unit(rng), se, group});
  }
  return points;
}

inline std::vector<double> linspace(double lo, double hi, int n) {
  std::vector<double> xs;
  for (int k = 0; k < n; ++k) xs.push_back(lo + (hi - lo) * k / (n - 1));
  return xs;
}

// n points spaced evenly in log x, lo..hi (lo > 0).
inline std::vector<double> logspace(double lo, double hi, int n) {
  std::vector<double> xs;
  for (int k = 0; k < n; ++k) xs.push_back(lo * std::pow(hi / lo, static_cast<double>(k) / (n - 1)));
  return xs;
}

}  // namespace fit_test
