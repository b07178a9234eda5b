// The delta method on the law's parameters against the derivatives of the incline's
// closed form, v_s = (2/3) (m tan theta)^(1/(2-n)) (phi g cos theta)^(1/2) H^(3/2).
#include <gtest/gtest.h>

#include <cmath>

#include "continuum/inclined_flow.hpp"
#include "continuum/law_uncertainty.hpp"

namespace continuum {
namespace {

TEST(LawUncertainty, SurfaceSpeedErrorMatchesTheClosedFormsDerivatives) {
  ContinuumLaw law;
  law.viscosity = {2.0, 1.92};
  law.solid_fraction.low = law.solid_fraction.high = {0.6, 0.0, 0.5};  // phi constant
  InclinedFlowSettings s;
  s.angle_deg = 20.0;
  s.layer_height = 30.0;
  auto surface = [&](const ContinuumLaw& l) { return solveInclinedFlow(l, s).surface_velocity; };
  const double sm = 0.014, sn = 0.0035, rho = 0.9;  // strongly correlated, as the fits' m and n are
  LawCovariance c{{LawParameter::kM, LawParameter::kN}, Eigen::MatrixXd(2, 2)};
  c.covariance << sm * sm, rho * sm * sn, rho * sm * sn, sn * sn;
  const double v = surface(law), t = std::tan(20.0 * M_PI / 180.0);
  const double dm = v / (2.0 * (2.0 - 1.92)), dn = v * std::log(2.0 * t) / std::pow(2.0 - 1.92, 2);
  const double expected = std::sqrt(dm * dm * sm * sm + dn * dn * sn * sn + 2.0 * rho * dm * dn * sm * sn);
  EXPECT_NEAR(propagatedStandardError(law, c, surface), expected, 1e-4 * expected);
  // uncorrelated, the same errors give a larger spread: the correlation is what pins v_s
  LawCovariance independent = c;
  independent.covariance(0, 1) = independent.covariance(1, 0) = 0.0;
  EXPECT_GT(propagatedStandardError(law, independent, surface), 1.5 * expected);
  EXPECT_TRUE(std::isnan(propagatedStandardError(law, LawCovariance{}, surface)));
  LawCovariance bad{{LawParameter::kM}, Eigen::MatrixXd(2, 2)};
  EXPECT_THROW(propagatedStandardError(law, bad, surface), std::invalid_argument);
}

TEST(LawUncertainty, TheNormalStressRatioEntersAsItsPowerOneOverTwoMinusN) {
  ContinuumLaw law;
  law.viscosity = {2.0, 1.92};
  law.solid_fraction.low = law.solid_fraction.high = {0.6, 0.0, 0.5};
  law.normal_stress_y = {1.04, 1.04, 0.01};  // constant: v_s ~ k^(1/(2-n) - 1/2)
  InclinedFlowSettings s;
  s.angle_deg = 22.0;
  auto surface = [&](const ContinuumLaw& l) { return solveInclinedFlow(l, s).surface_velocity; };
  const double sk = 0.002;
  LawCovariance c{{LawParameter::kRatioYK0, LawParameter::kRatioYKInf}, Eigen::MatrixXd(2, 2)};
  c.covariance << sk * sk, sk * sk, sk * sk, sk * sk;  // k_0 and k_inf move together: k moves by sk
  const double v = surface(law);
  const double expected = v * (1.0 / (2.0 - 1.92) - 0.5) * sk / 1.04;
  EXPECT_NEAR(propagatedStandardError(law, c, surface), expected, 1e-3 * expected);
}

}  // namespace
}  // namespace continuum
