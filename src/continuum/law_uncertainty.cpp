#include "continuum/law_uncertainty.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace continuum {

double& parameterOf(ContinuumLaw& law, LawParameter p) {
  switch (p) {
    case LawParameter::kM: return law.viscosity.m;
    case LawParameter::kN: return law.viscosity.n;
    case LawParameter::kRatioYK0: return law.normal_stress_y.k_0;
    case LawParameter::kRatioYKInf: return law.normal_stress_y.k_inf;
    case LawParameter::kRatioYIk: return law.normal_stress_y.I_k;
    case LawParameter::kRatioZK0: return law.normal_stress_z.k_0;
    case LawParameter::kRatioZKInf: return law.normal_stress_z.k_inf;
    case LawParameter::kRatioZIk: return law.normal_stress_z.I_k;
  }
  throw std::invalid_argument("law parameter " + std::to_string(static_cast<int>(p)) + " is not known");
}

double propagatedStandardError(const ContinuumLaw& law, const LawCovariance& c,
                               const std::function<double(const ContinuumLaw&)>& f) {
  const std::size_t n = c.parameters.size();
  if (static_cast<std::size_t>(c.covariance.rows()) != n || static_cast<std::size_t>(c.covariance.cols()) != n)
    throw std::invalid_argument("law covariance is " + std::to_string(c.covariance.rows()) + " x " +
                                std::to_string(c.covariance.cols()) + " for " + std::to_string(n) + " parameters");
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd jacobian(n);
  for (std::size_t i = 0; i < n; ++i) {
    // a step well inside the parameter's own error, so that the derivative is local
    const double se = std::sqrt(std::max(c.covariance(i, i), 0.0));
    ContinuumLaw up = law, down = law;
    const double h = se > 0.0 ? 1e-2 * se : 1e-6 * std::max(std::abs(parameterOf(up, c.parameters[i])), 1.0);
    parameterOf(up, c.parameters[i]) += h;
    parameterOf(down, c.parameters[i]) -= h;
    jacobian(i) = (f(up) - f(down)) / (2.0 * h);
  }
  return std::sqrt(std::max(jacobian.dot(c.covariance * jacobian), 0.0));
}

}  // namespace continuum
