// Error models beyond the points' own standard errors (doc/DESIGN.md Sec. 6). The fits pool points
// of several cases (outlets, angles) whose offsets from one law are real (paper Sec.
// III.C: the spread is larger than the standard error), so neighbouring points of one
// case are not independent and 1/se^2 weights alone understate the parameter errors.
//   - caseJackknifeErrors: delete one case at a time, refit, and take the jackknife
//     spread of the parameters, SE^2 = (C-1)/C sum_c (p_(c) - p_mean)^2: honest for
//     case-level scatter, with C - 1 degrees of freedom.
//   - fitWithIntrinsicScatter: se_k^2 + (s y_k)^2 with the relative scatter s >= 0 chosen
//     so that chi2/dof = 1 (s = 0 when the points already scatter no more than their se).
// bench/weighting_study.cpp compares them on synthetic data made like the DEM's.
#pragma once
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "fit/least_squares.hpp"

namespace fit {

// The distinct groups (cases) of the points, in increasing order.
inline std::vector<int> groupsOf(const std::vector<DataPoint>& points) {
  std::map<int, int> seen;
  for (const DataPoint& p : points) seen[p.group] = 1;
  std::vector<int> groups;
  for (const auto& [g, one] : seen) groups.push_back(g);
  return groups;
}

// One SE per parameter; NaN for every parameter when there are fewer than 3 cases or a
// delete-one fit fails (too few points, no usable solution) or holds a parameter on a bound.
template <class Model>
std::vector<double> caseJackknifeErrors(const Model& model, const std::vector<DataPoint>& points,
                                        const FitSpec& spec, const std::vector<double>& full_parameters) {
  const std::size_t n = full_parameters.size();
  const std::vector<double> none(n, std::numeric_limits<double>::quiet_NaN());
  const std::vector<int> groups = groupsOf(points);
  if (groups.size() < 3) return none;
  FitSpec refit = spec;
  refit.initial_guess = full_parameters;
  std::vector<std::vector<double>> replicas;
  for (int left_out : groups) {
    std::vector<DataPoint> kept;
    for (const DataPoint& p : points)
      if (p.group != left_out) kept.push_back(p);
    FitResult r;
    try {
      r = fitWeightedLeastSquares(model, kept, refit);
    } catch (const std::exception&) {
      return none;
    }
    if (r.status != FitStatus::kOk) return none;
    replicas.push_back(r.parameters);
  }
  const double c = static_cast<double>(replicas.size());
  std::vector<double> se(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    double mean = 0.0;
    for (const auto& p : replicas) mean += p[k] / c;
    double ss = 0.0;
    for (const auto& p : replicas) ss += (p[k] - mean) * (p[k] - mean);
    se[k] = std::sqrt((c - 1.0) / c * ss);
  }
  return se;
}

struct ScatterFit {
  FitResult result;             // with the inflated standard errors, errors not rescaled
  double relative_scatter = 0;  // s
};

template <class Model>
ScatterFit fitWithIntrinsicScatter(const Model& model, const std::vector<DataPoint>& points, const FitSpec& spec) {
  FitSpec unscaled = spec;
  unscaled.options.scale_errors_by_reduced_chi2 = false;
  auto inflated = [&](double s) {
    std::vector<DataPoint> q = points;
    for (DataPoint& p : q) p.se = std::sqrt(p.se * p.se + s * s * p.y * p.y);
    return q;
  };
  ScatterFit out{fitWeightedLeastSquares(model, points, unscaled), 0.0};
  if (out.result.status == FitStatus::kFailed || out.result.reduced_chi2 <= 1.0) return out;
  // chi2/dof falls as s grows: bisect on log s between 1e-6 and 10
  double lo = 1e-6, hi = 10.0;
  for (int k = 0; k < 60; ++k) {
    const double mid = std::sqrt(lo * hi);
    const FitResult r = fitWeightedLeastSquares(model, inflated(mid), unscaled);
    (r.reduced_chi2 > 1.0 ? lo : hi) = mid;
  }
  out.relative_scatter = std::sqrt(lo * hi);
  out.result = fitWeightedLeastSquares(model, inflated(out.relative_scatter), unscaled);
  return out;
}

}  // namespace fit
