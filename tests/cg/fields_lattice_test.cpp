#include <gtest/gtest.h>

#include <cmath>

#include "cg/fields.hpp"
#include "cg/moments.hpp"
#include "particle_batch.hpp"

namespace {
constexpr double kPi = 3.14159265358979323846;
}

// Simple cubic lattice of spacing 1 with one particle (R = 1/2) at each box centre.
TEST(FieldsLattice, SimpleCubicGivesExactDensitySolidFractionAndVelocity) {
  const cg::BoxGrid grid({0.0, 4, 1.0, 1.0, true}, {0.0, 5, 1.0, 1.0, false},
                         {0.0, 3, 1.0, 1.0, true});
  cg::MomentAccumulator acc(grid);
  const int samples = 3;
  for (int s = 0; s < samples; ++s) {
    cg_test::ParticleBatch batch;
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 4; ++i) batch.add(i + 0.5, j + 0.5, k + 0.5, 0.3, -0.2, 0.1, 0.5, 2.0);
    batch.addTo(acc);
    acc.endSample();
  }
  const cg::Fields f = cg::computeFields(grid, acc.sums(), static_cast<double>(acc.samples()));
  for (std::size_t b = 0; b < grid.boxCount(); ++b) {
    EXPECT_DOUBLE_EQ(f.number_density[b], 1.0);  // one particle per unit box
    EXPECT_NEAR(f.phi[b], kPi / 6.0, 1e-15);      // (4/3) pi (1/2)^3 / 1^3
    EXPECT_DOUBLE_EQ(f.velocity[3 * b + 0], 0.3);
    EXPECT_DOUBLE_EQ(f.velocity[3 * b + 1], -0.2);
    EXPECT_DOUBLE_EQ(f.velocity[3 * b + 2], 0.1);
    for (int k = 0; k < 9; ++k) {
      EXPECT_NEAR(f.grad_v[9 * b + k], 0.0, 1e-15);       // uniform flow
      EXPECT_NEAR(f.fluctuation[9 * b + k], 0.0, 1e-15);  // every c equals v
      EXPECT_NEAR(f.stress_streaming[9 * b + k], 0.0, 1e-15);
      EXPECT_DOUBLE_EQ(f.stress_collisional[9 * b + k], 0.0);  // no contacts
    }
  }
}

TEST(FieldsLattice, ZAveragedLatticeKeepsDensityAndSolidFraction) {
  const cg::BoxGrid grid({0.0, 4, 1.0, 1.0, true}, {0.0, 5, 1.0, 1.0, false},
                         {0.0, 3, 1.0, 1.0, true});
  cg::MomentAccumulator acc(grid);
  cg_test::ParticleBatch batch;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 4; ++i) batch.add(i + 0.5, j + 0.5, k + 0.5, 1.0, 0.0, 0.0);
  batch.addTo(acc);
  acc.endSample();
  const cg::Fields f = cg::computeFields(grid.zAveraged(), cg::sumOverZ(grid, acc.sums()), 1.0);
  ASSERT_EQ(f.number_density.size(), 20u);  // n_x n_y = 4 x 5
  for (std::size_t b = 0; b < 20; ++b) {
    EXPECT_DOUBLE_EQ(f.number_density[b], 1.0);  // 3 particles / (3 x 1^3)
    EXPECT_NEAR(f.phi[b], kPi / 6.0, 1e-15);
  }
}

TEST(FieldsLattice, EmptyBoxHasZeroDensityAndNaNVelocity) {
  const cg::BoxGrid grid({0.0, 2, 1.0, 1.0, false}, {0.0, 1, 1.0, 1.0, false},
                         {0.0, 1, 1.0, 1.0, false});
  cg::MomentAccumulator acc(grid);
  cg_test::ParticleBatch batch;
  batch.add(0.5, 0.5, 0.5, 1.0, 0.0, 0.0);  // box 0 only
  batch.addTo(acc);
  acc.endSample();
  const cg::Fields f = cg::computeFields(grid, acc.sums(), 1.0);
  EXPECT_DOUBLE_EQ(f.number_density[1], 0.0);
  EXPECT_DOUBLE_EQ(f.phi[1], 0.0);
  EXPECT_TRUE(std::isnan(f.velocity[3]));
  EXPECT_TRUE(std::isnan(f.stress[9]));
  EXPECT_DOUBLE_EQ(f.velocity[0], 1.0);
  EXPECT_TRUE(std::isnan(f.grad_v[0]));  // dv_x/dx: the only x neighbour is empty
  EXPECT_DOUBLE_EQ(f.grad_v[4], 0.0);    // dv_y/dy: a single box along y, derivative 0
}

TEST(FieldsLattice, RejectsMomentsOfAnotherGrid) {
  const cg::BoxGrid grid({0.0, 2, 1.0, 1.0, false}, {0.0, 1, 1.0, 1.0, false},
                         {0.0, 1, 1.0, 1.0, false});
  EXPECT_THROW(cg::computeFields(grid, std::vector<double>(cg::moment::kPerBox, 0.0), 1.0),
               std::invalid_argument);  // one box of moments for a 2-box grid
}
