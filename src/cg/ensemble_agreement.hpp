// Do two ensembles of one case agree, and are their standard errors alike (doc/DESIGN.md Sec. 9:
// members branched from one spin-up against fully independent runs from rest)?
// Per point, each ensemble's per-run scatter is se sqrt(N); if the branched members
// were not independent, their scatter would fall short of the independent runs'.
#pragma once
#include <cstddef>
#include <vector>

namespace cg {

struct EnsembleSample {
  const std::vector<double>& mean;
  const std::vector<double>& standard_error;
  std::size_t runs;
};

struct EnsembleAgreement {
  std::size_t points = 0;          // compared (both se finite and > 0, selected)
  double scatter_ratio = 0.0;      // median of (se_b sqrt(N_b)) / (se_a sqrt(N_a))
  double rms_z = 0.0;              // of z = (mean_b - mean_a) / sqrt(se_a^2 + se_b^2)
  double fraction_beyond_2 = 0.0;  // of |z| > 2 (about 5 % when both agree and their se hold)
};

// Over the points where `selected` is true (all when it is empty). Throws
// std::invalid_argument when the arrays differ in size or no point is comparable.
EnsembleAgreement compareEnsembles(const EnsembleSample& a, const EnsembleSample& b,
                                   const std::vector<bool>& selected = {});

}  // namespace cg
