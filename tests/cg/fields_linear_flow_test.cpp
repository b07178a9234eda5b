// A linear velocity field c = v0 + A r: the coarse-grained v and grad v recover
// v0 + A r_b and A (central and one-sided differences are exact for a linear
// field when each box's particles are centred on the box), and the corrected
// fluctuation C = c - v - A dr vanishes, while the uncorrected <cc> - vv does not.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cg/fields.hpp"
#include "cg/moments.hpp"
#include "particle_batch.hpp"

namespace {

// Particles in mirror pairs about each box centre, so the box centroid is r_b.
cg_test::ParticleBatch linearFlow(const cg::BoxGrid& grid, const double v0[3],
                                  const double A[9], int pairs_per_box, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> offset(-0.45, 0.45), mass(0.5, 1.5);
  cg_test::ParticleBatch batch;
  for (std::size_t iz = 0; iz < grid.z().count; ++iz)
    for (std::size_t iy = 0; iy < grid.y().count; ++iy)
      for (std::size_t ix = 0; ix < grid.x().count; ++ix)
        for (int p = 0; p < pairs_per_box; ++p) {
          const double d[3] = {offset(rng), offset(rng), offset(rng)};
          const double m = mass(rng);
          for (double sign : {1.0, -1.0}) {
            const double r[3] = {grid.x().centre(ix) + sign * d[0],
                                 grid.y().centre(iy) + sign * d[1],
                                 grid.z().centre(iz) + sign * d[2]};
            double c[3];
            for (int i = 0; i < 3; ++i)
              c[i] = v0[i] + A[3 * i] * r[0] + A[3 * i + 1] * r[1] + A[3 * i + 2] * r[2];
            batch.add(r[0], r[1], r[2], c[0], c[1], c[2], 0.5, m);
          }
        }
  return batch;
}

}  // namespace

TEST(FieldsLinearFlow, ZAveragedPathRecoversInPlaneGradientAndZeroFluctuation) {
  const double v0[3] = {0.2, -0.4, 0.05};
  // In-plane parts only (no z-derivative): the z-averaged path sets d/dz = 0.
  const double A[9] = {0.3, 1.1, 0.0,    // dv_x/dx, dv_x/dy
                       -0.5, -0.3, 0.0,  // dv_y/dx, dv_y/dy
                       0.2, 0.7, 0.0};   // dv_z/dx, dv_z/dy
  const cg::BoxGrid grid({-3.0, 6, 1.0, 1.0, false}, {0.0, 5, 1.0, 1.0, false},
                         {0.0, 4, 1.0, 1.0, true});
  cg::MomentAccumulator acc(grid);
  for (unsigned s = 0; s < 2; ++s) {
    linearFlow(grid, v0, A, 6, 10 + s).addTo(acc);
    acc.endSample();
  }
  const cg::BoxGrid flat = grid.zAveraged();
  const std::vector<double> moments = cg::sumOverZ(grid, acc.sums());
  const cg::Fields f = cg::computeFields(flat, moments, 2.0);
  double largest_uncorrected = 0.0;
  for (std::size_t iy = 0; iy < flat.y().count; ++iy)
    for (std::size_t ix = 0; ix < flat.x().count; ++ix) {
      const std::size_t b = flat.index(ix, iy, 0);
      const double rb[2] = {flat.x().centre(ix), flat.y().centre(iy)};
      for (int i = 0; i < 3; ++i) {
        // v = v0 + A r_b; the z part of A is 0 so the mean z does not enter.
        EXPECT_NEAR(f.velocity[3 * b + i], v0[i] + A[3 * i] * rb[0] + A[3 * i + 1] * rb[1],
                    1e-12);
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(f.grad_v[9 * b + 3 * i + j], A[3 * i + j], 1e-12);
      }
      EXPECT_NEAR(f.div_v[b], 0.0, 1e-12);  // tr A = 0.3 - 0.3 + 0
      const double* box = &moments[b * cg::moment::kPerBox];
      const double N = box[cg::moment::kCount];
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) {
          EXPECT_NEAR(f.fluctuation[9 * b + 3 * i + k], 0.0, 1e-12);  // C = 0 exactly
          EXPECT_NEAR(f.stress_streaming[9 * b + 3 * i + k], 0.0, 1e-12);
          // Uncorrected <c c> - v v = A <dr dr> A^T, nonzero for scattered particles.
          const double uncorrected = box[cg::moment::kVelocityVelocity + 3 * i + k] / N -
                                     f.velocity[3 * b + i] * f.velocity[3 * b + k];
          largest_uncorrected = std::max(largest_uncorrected, std::abs(uncorrected));
        }
    }
  // A <dr dr> A^T with <dr_x^2> ~ 0.45^2/3: about 1.1^2 x 0.07 = 0.08 for xx.
  EXPECT_GT(largest_uncorrected, 0.02);
}

TEST(FieldsLinearFlow, ThreeDimensionalPathRecoversTheFullGradient) {
  const double v0[3] = {-0.1, 0.3, 0.6};
  const double A[9] = {0.4, 0.9, -0.2,   //
                       0.1, -0.7, 0.5,   //
                       -0.3, 0.2, 0.8};  // tr A = 0.5
  // Bounded in every axis: a linear field is not periodic.
  const cg::BoxGrid grid({0.0, 4, 1.0, 1.0, false}, {0.0, 3, 1.0, 1.0, false},
                         {0.0, 3, 1.0, 1.0, false});
  cg::MomentAccumulator acc(grid);
  linearFlow(grid, v0, A, 5, 42).addTo(acc);
  acc.endSample();
  const cg::Fields f = cg::computeFields(grid, acc.sums(), 1.0);
  for (std::size_t b = 0; b < grid.boxCount(); ++b) {
    for (int k = 0; k < 9; ++k) {
      EXPECT_NEAR(f.grad_v[9 * b + k], A[k], 1e-12);
      EXPECT_NEAR(f.fluctuation[9 * b + k], 0.0, 1e-12);
    }
    EXPECT_NEAR(f.div_v[b], 0.5, 1e-12);  // tr A
  }
}
