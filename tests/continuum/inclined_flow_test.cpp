// The incline's fully developed profile against the appendix's closed form (doc/DESIGN.md typo 4).
#include <gtest/gtest.h>

#include <cmath>

#include "continuum/inclined_flow.hpp"
#include "continuum/power_law_fluid.hpp"

namespace continuum {
namespace {

ContinuumLaw paperLaw() {
  ContinuumLaw law;
  law.viscosity = {2.024, 1.922};                   // paper Sec. III.C, inclined fit
  law.solid_fraction.low = {0.64, 0.077, 0.163};    // Table 1, inclined
  law.solid_fraction.high = law.solid_fraction.low;
  return law;
}

TEST(InclinedFlow, MatchesTheAppendixClosedFormAtEveryPaperAngle) {
  const ContinuumLaw law = paperLaw();
  for (double angle = 19.5; angle <= 22.5 + 1e-9; angle += 0.5) {
    InclinedFlowSettings s;
    s.angle_deg = angle;
    s.layer_height = 36.0;
    const InclinedFlowProfile p = solveInclinedFlow(law, s);
    for (std::size_t k = 0; k < p.height.size(); ++k) {
      const double exact = appendixVelocity(law, angle, s.layer_height, p.solid_fraction, p.height[k]);
      EXPECT_NEAR(p.velocity[k], exact, 1e-8 * std::max(1.0, std::abs(exact))) << angle << " " << p.height[k];
    }
    EXPECT_DOUBLE_EQ(p.velocity.front(), 0.0);  // v_x(0) = int_0^0 gdot = 0
  }
}

TEST(InclinedFlow, InertialNumberAndSolidFractionFollowFromTanTheta) {
  const ContinuumLaw law = paperLaw();
  InclinedFlowSettings s;
  s.angle_deg = 22.5;
  const InclinedFlowProfile p = solveInclinedFlow(law, s);
  // I = (m tan 22.5)^(1/(2-n)) = (2.024 * 0.414214)^(1/0.078) = 0.838369^12.8205 = 0.104...
  const double expected_i = std::pow(2.024 * std::tan(22.5 * M_PI / 180.0), 1.0 / (2.0 - 1.922));
  EXPECT_NEAR(p.inertial_number, expected_i, 1e-12);
  EXPECT_NEAR(p.inertial_number, 0.104, 0.003);
  // phi = 0.64 - 0.077 I^0.163 at that I.
  EXPECT_NEAR(p.solid_fraction, 0.64 - 0.077 * std::pow(expected_i, 0.163), 1e-12);
  // mu = tau/P = tan(theta) at every height; P(0) = rho g cos(theta) phi H.
  EXPECT_NEAR(p.shear_stress[10] / p.pressure[10], std::tan(22.5 * M_PI / 180.0), 1e-12);
  EXPECT_NEAR(p.pressure.front(), std::cos(22.5 * M_PI / 180.0) * p.solid_fraction * 36.0, 1e-9);
  // Surface speed = (2/3) I sqrt(g phi cos theta) H^1.5 (closed form at y = H).
  EXPECT_NEAR(p.surface_velocity,
              2.0 / 3.0 * expected_i * std::sqrt(p.solid_fraction * std::cos(22.5 * M_PI / 180.0)) * std::pow(36.0, 1.5),
              1e-8);
}

TEST(InclinedFlow, SteeperIsFaster) {
  const ContinuumLaw law = paperLaw();
  InclinedFlowSettings s;
  s.angle_deg = 20.0;
  const double slow = solveInclinedFlow(law, s).surface_velocity;
  s.angle_deg = 21.0;
  EXPECT_GT(solveInclinedFlow(law, s).surface_velocity, slow);  // I grows with tan(theta)
}

TEST(InclinedFlow, RejectsAnAngleOutsideTheRange) {
  InclinedFlowSettings s;
  s.angle_deg = 95.0;
  EXPECT_THROW(solveInclinedFlow(paperLaw(), s), std::invalid_argument);
  ContinuumLaw bad = paperLaw();
  bad.viscosity.n = 2.5;  // mu = I^(2-n)/m would fall with I
  s.angle_deg = 20.0;
  EXPECT_THROW(solveInclinedFlow(bad, s), std::invalid_argument);
}

TEST(ContinuumLaw, RefusesASolidFractionThatVanishesWhereTheSolverGoes) {
  EXPECT_NO_THROW(validate(paperLaw()));
  ContinuumLaw bad = paperLaw();
  bad.solid_fraction.high = {0.6266, 4.78, 2.0};  // a noisy fit's branch: phi < 0 at I = 0.36
  bad.solid_fraction.split = 0.03;
  try {
    validate(bad);
    ADD_FAILURE() << "accepted a branch with phi(1) < 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("solid_fraction.high phi(I = 1)"), std::string::npos) << e.what();
  }
  // the low branch is checked only up to the split, where it applies
  ContinuumLaw split = paperLaw();
  split.solid_fraction.low = {0.644, 0.256, 0.481};  // Table 1, bin I <= 0.03: phi(1) = 0.388
  split.solid_fraction.high = {0.662, 0.112, 0.169};
  split.solid_fraction.split = 0.03;
  EXPECT_NO_THROW(validate(split));
  split.solid_fraction.low = {0.644, 20.0, 0.5};  // phi(0.03) = -2.8
  EXPECT_THROW(validate(split), std::invalid_argument);
}

// The Jop law mu(I) = mu_s + (mu_m - mu_s)/(1 + I0/I): tan(theta) fixes
// I = I0 (tan - mu_s)/(mu_m - tan), so the layer is Bagnold's, v_s = (2/3)(I/d) sqrt(phi g cos) H^(3/2);
// an angle with tan(theta) outside (mu_s, mu_m) has no steady flow.
TEST(InclinedFlow, TheJopLawGivesBagnoldsProfileInsideItsFrictionRange) {
  ContinuumLaw law = paperLaw();
  law.model = ViscosityModel::kJop;
  law.jop = {0.38, 0.64, 0.28};
  InclinedFlowSettings s;
  s.angle_deg = 22.5;
  s.layer_height = 30.0;
  const InclinedFlowProfile p = solveInclinedFlow(law, s);
  const double t = std::tan(22.5 * M_PI / 180.0);
  const double inertial = 0.28 * (t - 0.38) / (0.64 - t);
  EXPECT_NEAR(p.inertial_number, inertial, 1e-12);
  EXPECT_NEAR(frictionOf(law, inertial), t, 1e-12);
  const double bagnold = 2.0 / 3.0 * inertial * std::sqrt(p.solid_fraction * std::cos(22.5 * M_PI / 180.0)) *
                         std::pow(30.0, 1.5);
  EXPECT_NEAR(p.surface_velocity, bagnold, 1e-8 * bagnold);
  // eta = mu(I) P / gdot
  EXPECT_NEAR(viscosityOf(law, 0.5, 2.0), frictionOf(law, inertialNumber(law.constants, 0.5, 2.0)) * 2.0 / 0.5, 1e-14);
  s.angle_deg = 19.0;  // tan = 0.344 < mu_s
  EXPECT_THROW(solveInclinedFlow(law, s), std::invalid_argument);
  law.jop.mu_m = 0.3;  // below mu_s: not a Jop law
  EXPECT_THROW(validate(law), std::invalid_argument);
}

// The law's P is tr(sigma)/3 = sigma_yy / k_y (doc/DESIGN.md Sec. 10): with a constant k_y,
// mu = k_y tan(theta), I = (m k_y tan theta)^(1/(2-n)) and gdot ~ I sqrt(P), so the
// surface speed is the closed form's with I and a pressure k_y times smaller.
TEST(InclinedFlow, ANormalStressRatioRaisesMuAndLowersThePressure) {
  ContinuumLaw law = paperLaw();
  const double k_y = 1.04;
  law.normal_stress_y = {k_y, k_y, 0.01};
  InclinedFlowSettings s;
  s.angle_deg = 21.5;
  s.layer_height = 36.0;
  const InclinedFlowProfile p = solveInclinedFlow(law, s);
  const double t = std::tan(21.5 * M_PI / 180.0), c = std::cos(21.5 * M_PI / 180.0);
  const double inertial = std::pow(2.024 * k_y * t, 1.0 / (2.0 - 1.922));
  EXPECT_NEAR(p.inertial_number, inertial, 1e-10 * inertial);
  EXPECT_NEAR(p.friction, k_y * t, 1e-12);
  EXPECT_NEAR(p.shear_stress[20] / p.pressure[20], k_y * t, 1e-12);
  EXPECT_NEAR(p.pressure.front(), c * p.solid_fraction * 36.0 / k_y, 1e-9);
  EXPECT_NEAR(p.surface_velocity,
              2.0 / 3.0 * inertial * std::sqrt(p.solid_fraction * c / k_y) * std::pow(36.0, 1.5), 1e-7);
  // 4 % more mu is (1.04)^(1/0.078) = 1.65 times the I of k_y = 1: the exponent 1/(2-n)
  const double isotropic = solveInclinedFlow(paperLaw(), s).inertial_number;
  EXPECT_NEAR(p.inertial_number / isotropic, std::pow(k_y, 1.0 / 0.078), 1e-8);
}

TEST(InclinedFlow, AnInertialNumberDependentRatioIsSolvedSelfConsistently) {
  ContinuumLaw law = paperLaw();
  law.normal_stress_y = {1.0, 1.06, 0.03};  // rises with I as the DEM's P_y'/P does
  for (double angle : {19.5, 21.0, 22.5}) {
    InclinedFlowSettings s;
    s.angle_deg = angle;
    const InclinedFlowProfile p = solveInclinedFlow(law, s);
    const double k = stressRatio(law.normal_stress_y, p.inertial_number);
    EXPECT_GT(k, 1.0);
    EXPECT_LT(k, 1.06);
    EXPECT_NEAR(p.normal_stress_ratio, k, 1e-15);
    EXPECT_NEAR(frictionOf(law, p.inertial_number), std::tan(angle * M_PI / 180.0) * k, 1e-10) << angle;
  }
  // A fit whose k_0 (at I -> 0) lies far below its data's range, as the DEM's does: held at
  // its value at the least fitted I, it gives no spurious layer at I ~ 1e-4.
  ContinuumLaw held = paperLaw();
  held.normal_stress_y = {0.5, 1.044, 5.5e-4, 0.015, 0.2};
  InclinedFlowSettings s19;
  s19.angle_deg = 19.5;
  const InclinedFlowProfile slow = solveInclinedFlow(held, s19);
  EXPECT_GT(slow.inertial_number, 0.01);
  EXPECT_NEAR(slow.normal_stress_ratio, stressRatio(held.normal_stress_y, slow.inertial_number), 1e-15);
  EXPECT_NEAR(stressRatio(held.normal_stress_y, 1e-5), stressRatio(held.normal_stress_y, 0.015), 1e-15);
  held.normal_stress_y.held_below = 0.0;  // extrapolated: the law's mu crosses tan(theta) k_y near I = 1e-4
  EXPECT_LT(solveInclinedFlow(held, s19).inertial_number, 1e-3);
  law.normal_stress_y.k_inf = 3.2;  // P_y' > tr(sigma): not a stress ratio
  EXPECT_THROW(validate(law), std::invalid_argument);
}

// Above the largest I of the phi fits, phi is held, not extrapolated: a branch that
// vanishes at I = 1 is admissible when held from I = 0.2.
TEST(ContinuumLaw, SolidFractionIsHeldAboveTheFittedRange) {
  ContinuumLaw law = paperLaw();
  law.solid_fraction.high = {0.598, 0.52, 1.79};  // phi(1) = 0.078
  law.solid_fraction.split = 0.03;
  EXPECT_THROW(validate(law), std::invalid_argument);
  law.solid_fraction.held_above = 0.2;
  EXPECT_NO_THROW(validate(law));
  const double at_top = 0.598 - 0.52 * std::pow(0.2, 1.79);
  EXPECT_NEAR(solidFraction(law.solid_fraction, 0.2), at_top, 1e-15);
  EXPECT_NEAR(solidFraction(law.solid_fraction, 0.9), at_top, 1e-15);
  EXPECT_NEAR(solidFraction(law.solid_fraction, 0.1), 0.598 - 0.52 * std::pow(0.1, 1.79), 1e-15);
}

TEST(InclinedFlow, ALawOffByAFractionMovesTheLayerAsInertialNumberFactorSays) {
  // Data 1% above the law's 1/eta_hat (m -> 1.01 m) or its P_y'/P (k_y -> 1.01 k_y): the
  // layer of that data flows at velocityFactor times the law's (constant phi: exact).
  ContinuumLaw law = paperLaw();
  law.solid_fraction.low = law.solid_fraction.high = {0.6, 0.0, 1.0};
  law.normal_stress_y = {1.04, 1.04, 0.01};
  InclinedFlowSettings s;
  s.angle_deg = 21.0;
  const double v = solveInclinedFlow(law, s).surface_velocity;
  ContinuumLaw stiffer = law, steeper = law;
  stiffer.viscosity.m *= 1.01;
  steeper.normal_stress_y = {1.04 * 1.01, 1.04 * 1.01, 0.01};
  const double n = law.viscosity.n, factor = inertialNumberFactor(0.01, n);
  EXPECT_GT(factor, 1.1);  // 1/(2-n) ~ 13: a 1% miss is a 13% faster layer
  EXPECT_NEAR(solveInclinedFlow(stiffer, s).surface_velocity / v, velocityFactor(0.01, 0.0, n), 1e-9);
  EXPECT_NEAR(solveInclinedFlow(steeper, s).surface_velocity / v, velocityFactor(0.0, 0.01, n), 1e-9);
  EXPECT_NEAR(velocityFactor(0.0, 0.01, n), factor / std::sqrt(1.01), 1e-12);  // P = sigma_yy/k_y is lower
  ContinuumLaw both = steeper;
  both.viscosity.m *= 1.01;
  EXPECT_NEAR(solveInclinedFlow(both, s).surface_velocity / v, velocityFactor(0.01, 0.01, n), 1e-9);
  EXPECT_DOUBLE_EQ(inertialNumberFactor(0.0, 1.9), 1.0);
  EXPECT_THROW(inertialNumberFactor(0.01, 2.0), std::invalid_argument);
}

}  // namespace
}  // namespace continuum
