// How well a fitted curve describes its points (doc/DESIGN.md Sec. 6), from the normalised
// residuals z_k = (y_k - f(x_k)) / se_k of the points used:
//   - chi2/dof against its own spread: chi2/dof is 1 +- sqrt(2/dof) for a right model
//     with right errors, so a fit is poor when chi2/dof > 1 + k sqrt(2/dof);
//   - a runs test on the signs of z ordered by x (Wald-Wolfowitz): a curve of the wrong
//     shape leaves long runs of one sign, z_runs = (runs - mean)/sd < -k;
//   - the residuals by case (outlet or angle): a mean z far from 0 is a case offset.
// k = 3 in both tests (GoodnessCriterion), stated with every verdict.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "fit/least_squares.hpp"

namespace fit {

struct GoodnessCriterion {
  double significance = 3.0;  // k
};

struct CaseResiduals {
  int group = 0;
  std::size_t n = 0;
  double mean_z = 0.0;  // mean normalised residual
  double rms_z = 0.0;
};

struct GoodnessOfFit {
  double chi2 = 0.0;
  int dof = 0;
  double reduced_chi2 = 0.0;
  double reduced_chi2_limit = 0.0;  // 1 + k sqrt(2/dof)
  std::size_t runs = 0, positive = 0, negative = 0;
  double runs_z = 0.0;              // 0 when every residual has one sign or none
  std::vector<CaseResiduals> by_case;
  bool chi2_ok = false, runs_ok = false;
  bool good() const { return chi2_ok && runs_ok; }
  std::string verdict;  // "good", or "poor: " and which test failed, with its numbers
};

// z_k = (y_k - model_k) / se_k for the points, model_k the curve at x_k; dof = points
// minus fitted (free) parameters. Throws std::invalid_argument when the sizes differ or
// dof < 1.
GoodnessOfFit assessGoodness(const std::vector<DataPoint>& points, const std::vector<double>& model, int dof,
                             const GoodnessCriterion& criterion = {});

// The Wald-Wolfowitz runs statistic of a sequence of signs (true = positive):
// (runs - mu)/sigma with mu = 1 + 2 n+ n- / n, sigma^2 = (mu - 1)(mu - 2)/(n - 1).
double runsStatistic(const std::vector<bool>& positive, std::size_t* runs = nullptr);

}  // namespace fit
