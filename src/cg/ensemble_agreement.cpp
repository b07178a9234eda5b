#include "cg/ensemble_agreement.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cg {

EnsembleAgreement compareEnsembles(const EnsembleSample& a, const EnsembleSample& b,
                                   const std::vector<bool>& selected) {
  const std::size_t n = a.mean.size();
  if (a.standard_error.size() != n || b.mean.size() != n || b.standard_error.size() != n ||
      (!selected.empty() && selected.size() != n))
    throw std::invalid_argument("compareEnsembles: arrays of " + std::to_string(n) + " points differ in size");
  std::vector<double> ratios;
  double zz = 0.0;
  std::size_t beyond = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!selected.empty() && !selected[k]) continue;
    const double sa = a.standard_error[k], sb = b.standard_error[k];
    if (!(std::isfinite(sa) && std::isfinite(sb) && sa > 0.0 && sb > 0.0)) continue;
    ratios.push_back(sb * std::sqrt(static_cast<double>(b.runs)) / (sa * std::sqrt(static_cast<double>(a.runs))));
    const double z = (b.mean[k] - a.mean[k]) / std::sqrt(sa * sa + sb * sb);
    zz += z * z;
    beyond += std::fabs(z) > 2.0 ? 1 : 0;
  }
  if (ratios.empty()) throw std::invalid_argument("compareEnsembles: no point with finite standard errors in both");
  EnsembleAgreement r;
  r.points = ratios.size();
  std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
  r.scatter_ratio = ratios[ratios.size() / 2];
  r.rms_z = std::sqrt(zz / static_cast<double>(r.points));
  r.fraction_beyond_2 = static_cast<double>(beyond) / static_cast<double>(r.points);
  return r;
}

}  // namespace cg
