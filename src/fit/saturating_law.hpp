// A quantity that rises (or falls) from y_0 at I -> 0 to y_inf at I -> inf:
//   y(I) = y_0 + (y_inf - y_0) / (1 + I_0 / I),   p = (y_0, y_inf, I_0), x = I.
// Jop et al.'s mu(I) (paper Eq. jop, doc/DESIGN.md Sec. 6) is this form with the names
// (mu_s, mu_m, I0); the normal-stress ratios P_y'/P and P_z/P the continuum needs
// (doc/DESIGN.md Sec. 10) take it with (k_0, k_inf, I_k), or its limit k_0 = k_inf, a constant
// k, where the data do not determine the form (fit/correlations.hpp).
#pragma once
#include <string>
#include <vector>

namespace fit {

struct SaturatingLaw {
  static constexpr int kNumParameters = 3;
  std::vector<std::string> names = {"mu_s", "mu_m", "I0"};
  std::vector<std::string> parameterNames() const { return names; }
  template <class T>
  T operator()(const T* p, double inertial_number, int /*group*/) const {
    const T y_0 = p[0], y_inf = p[1], i0 = p[2];
    return y_0 + (y_inf - y_0) / (T(1.0) + i0 / T(inertial_number));
  }
};

// The form's limit y_0 = y_inf: a quantity that does not resolve a dependence on I.
struct ConstantLaw {
  static constexpr int kNumParameters = 1;
  std::vector<std::string> names = {"k"};
  std::vector<std::string> parameterNames() const { return names; }
  template <class T>
  T operator()(const T* p, double /*inertial_number*/, int /*group*/) const {
    return p[0];
  }
};

inline SaturatingLaw jopFriction() { return {}; }
inline SaturatingLaw normalStressRatio() { return {{"k_0", "k_inf", "I_k"}}; }

}  // namespace fit
