// The power laws of the paper's scaling relations (Sec. III.C, doc/DESIGN.md Sec. 6):
//   1/eta_bar = a I^b   (Eq. eta_I),   u_bar^2 = g I^h   (Eq. PI),
//   1/eta_hat = m I^n   (Eq. eta_I_1),
// all of the form y = A x^B with p = (A, B); the names of A and B are the paper's.
#pragma once
#include <ceres/jet.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace fit {

struct PowerLaw {
  static constexpr int kNumParameters = 2;
  std::string prefactor_name;  // "a", "g" or "m"
  std::string exponent_name;   // "b", "h" or "n"
  std::vector<std::string> parameterNames() const { return {prefactor_name, exponent_name}; }
  template <class T>
  T operator()(const T* p, double x, int /*group*/) const {
    using std::pow;
    return p[0] * pow(T(x), p[1]);
  }
};

}  // namespace fit
