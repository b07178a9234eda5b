// Velocity profile of a steady, fully developed inclined-surface flow that obeys
// 1/eta_hat = m I^n (paper appendix, Eq. xvel_fit, doc/DESIGN.md typo 4):
//   tau_xy = -rho g phi sin(th) (H - y),  P = rho g phi cos(th) (H - y)  =>  mu = tan(th);
//   mu = I^(2-n)/m (Eq. mu_I_2)  =>  I = (m tan th)^(1/(2-n));
//   gdot = I sqrt(P/rho)/d = (1/d) (m tan th)^(1/(2-n)) (g phi cos th)^(1/2) (H - y)^(1/2);
//   v_x(y) = int_0^y gdot = 2/(3d) (m tan th)^(1/(2-n)) (g phi cos th)^(1/2) (H^(3/2) - (H - y)^(3/2)),
// with no slip at the base (y = 0, measured from the top of the bumpy base) and H the
// flowing-layer height. m is fixed; the one fitted parameter is n. Each case (group)
// has its own angle th, mean solid fraction phi and H, so one n can fit several angles.
#pragma once
#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace fit {

struct InclineFlowCondition {
  double angle_rad = 0.0;       // th
  double solid_fraction = 0.0;  // phi, taken constant across the layer
  double layer_height = 0.0;    // H, free surface minus top of the base
};

struct InclineVelocityProfile {
  static constexpr int kNumParameters = 1;
  double m = 0.0;  // prefactor of 1/eta_hat = m I^n, held fixed
  double gravity = 1.0;
  double diameter = 1.0;
  std::vector<InclineFlowCondition> conditions;  // indexed by DataPoint::group

  std::vector<std::string> parameterNames() const { return {"n"}; }

  template <class T>
  T operator()(const T* p, double y, int group) const {
    using std::pow;
    const InclineFlowCondition& c = conditions.at(static_cast<std::size_t>(group));
    const double depth = std::max(c.layer_height - y, 0.0);  // no flow above the free surface
    const double shape = std::pow(c.layer_height, 1.5) - std::pow(depth, 1.5);
    const double scale = 2.0 / (3.0 * diameter) *
                         std::sqrt(gravity * c.solid_fraction * std::cos(c.angle_rad)) * shape;
    const T inertial_number = pow(T(m * std::tan(c.angle_rad)), T(1.0) / (T(2.0) - p[0]));
    return T(scale) * inertial_number;
  }
};

}  // namespace fit
