// How well the fits determine a continuum prediction: the delta method on the fitted
// law's parameters, var f = J C J^T, J_i = df/dp_i by central differences and C the
// fits' covariance (one block per fit; the fits are made independently). It says
// whether a miss against the DEM is beyond what the law itself can resolve (doc/DESIGN.md Sec. 10):
// v_x on the incline goes as I = (m k_y tan theta)^(1/(2-n)), so small errors of m and n
// are amplified 1/(2-n) ~ 12 times.
#pragma once
#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "continuum/power_law_fluid.hpp"

namespace continuum {

enum class LawParameter { kM, kN, kRatioYK0, kRatioYKInf, kRatioYIk, kRatioZK0, kRatioZKInf, kRatioZIk };

struct LawCovariance {
  std::vector<LawParameter> parameters;
  Eigen::MatrixXd covariance;  // [parameters x parameters]
};

double& parameterOf(ContinuumLaw& law, LawParameter p);

// The standard error of f(law), NaN when the covariance is empty. Throws
// std::invalid_argument when the covariance's size disagrees with its parameters.
double propagatedStandardError(const ContinuumLaw& law, const LawCovariance& c,
                               const std::function<double(const ContinuumLaw&)>& f);

}  // namespace continuum
