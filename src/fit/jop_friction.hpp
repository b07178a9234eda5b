// The mu(I) law of Jop et al. (paper Eq. jop, DESIGN Sec. 6):
//   mu(I) = mu_s + (mu_m - mu_s) / (1 + I_0 / I),
// parameters p = (mu_s, mu_m, I_0); x = I, the inertial number.
#pragma once
#include <string>
#include <vector>

namespace fit {

struct JopFriction {
  static constexpr int kNumParameters = 3;
  std::vector<std::string> parameterNames() const { return {"mu_s", "mu_m", "I0"}; }
  template <class T>
  T operator()(const T* p, double inertial_number, int /*group*/) const {
    const T mu_s = p[0], mu_m = p[1], i0 = p[2];
    return mu_s + (mu_m - mu_s) / (T(1.0) + i0 / T(inertial_number));
  }
};

}  // namespace fit
