// Solid fraction against inertial number (paper Eq. phi, Table 1, doc/DESIGN.md Sec. 6):
//   phi(I) = phi_m - r I^s,
// parameters p = (phi_m, r, s); x = I.
#pragma once
#include <ceres/jet.h>

#include <cmath>
#include <string>
#include <vector>

namespace fit {

struct SolidFractionLaw {
  static constexpr int kNumParameters = 3;
  std::vector<std::string> parameterNames() const { return {"phi_m", "r", "s"}; }
  template <class T>
  T operator()(const T* p, double inertial_number, int /*group*/) const {
    using std::pow;
    return p[0] - p[1] * pow(T(inertial_number), p[2]);
  }
};

}  // namespace fit
