// Two ensembles of one case compared point by point (cg/ensemble_agreement.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cg/ensemble_agreement.hpp"

namespace {

// Means and standard errors of `runs` draws per point: each draw is a shared part
// (weight `shared`, the same for every run of the ensemble) plus its own noise.
struct Ensemble {
  std::vector<double> mean, se;
};
Ensemble draw(std::size_t points, std::size_t runs, double shared, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Ensemble e;
  for (std::size_t k = 0; k < points; ++k) {
    const double common = normal(rng);
    std::vector<double> x(runs);
    double m = 0.0;
    for (double& v : x) m += v = shared * common + std::sqrt(1.0 - shared * shared) * normal(rng);
    m /= static_cast<double>(runs);
    double ss = 0.0;
    for (double v : x) ss += (v - m) * (v - m);
    e.mean.push_back(m);
    e.se.push_back(std::sqrt(ss / static_cast<double>(runs - 1) / static_cast<double>(runs)));
  }
  return e;
}

}  // namespace

TEST(EnsembleAgreement, IndependentEnsemblesOfOneCaseAgreeWithinTheirErrors) {
  std::mt19937_64 rng(7);
  const Ensemble a = draw(4000, 10, 0.0, rng), b = draw(4000, 6, 0.0, rng);
  const cg::EnsembleAgreement r = cg::compareEnsembles({a.mean, a.se, 10}, {b.mean, b.se, 6});
  EXPECT_EQ(r.points, 4000u);
  EXPECT_NEAR(r.scatter_ratio, 1.0, 0.1);
  EXPECT_NEAR(r.rms_z, 1.0, 0.15);
  EXPECT_NEAR(r.fraction_beyond_2, 0.06, 0.03);
}

TEST(EnsembleAgreement, MembersThatShareTheirStateScatterLessAndMissTheOtherEnsemble) {
  std::mt19937_64 rng(8);
  // 80 % of each member's variance shared: their scatter is sqrt(0.36) = 0.6 of an
  // independent ensemble's, and their mean is off by the shared part
  const Ensemble members = draw(4000, 10, 0.8, rng), independent = draw(4000, 6, 0.0, rng);
  const cg::EnsembleAgreement r =
      cg::compareEnsembles({members.mean, members.se, 10}, {independent.mean, independent.se, 6});
  EXPECT_GT(r.scatter_ratio, 1.4);
  EXPECT_GT(r.rms_z, 1.5);
  EXPECT_GT(r.fraction_beyond_2, 0.2);
}

TEST(EnsembleAgreement, OnlySelectedPointsWithErrorsInBothCount) {
  const std::vector<double> m = {1.0, 2.0, 3.0}, se = {0.1, 0.0, 0.1}, se_b = {0.2, 0.1, std::nan("")};
  const cg::EnsembleAgreement r = cg::compareEnsembles({m, se, 4}, {m, se_b, 4});
  EXPECT_EQ(r.points, 1u);  // point 1 has no se in a, point 2 none in b
  EXPECT_DOUBLE_EQ(r.scatter_ratio, 2.0);
  EXPECT_DOUBLE_EQ(r.rms_z, 0.0);
  EXPECT_THROW(cg::compareEnsembles({m, se, 4}, {m, se_b, 4}, {false, true, true}), std::invalid_argument);
  EXPECT_THROW(cg::compareEnsembles({m, se, 4}, {{1.0}, {0.1}, 4}), std::invalid_argument);
}
