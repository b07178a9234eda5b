// sigma_c = (1/(S V_b)) sum f_ij (x) (r_i - r_j) over the contacts whose
// contact point lies in the box (paper Sec. II; doc/DESIGN.md Sec. 4).
#include <gtest/gtest.h>

#include "cg/fields.hpp"
#include "cg/moments.hpp"

namespace {

dem::ContactSample contact(dem::Vec3 point, dem::Vec3 force, dem::Vec3 branch) {
  return {point, force, branch};
}

}  // namespace

TEST(CollisionalStress, EqualsTheHandSumAndIsSymmetricForCentralForces) {
  // Boxes of width 2 (V_b = 8), two along x.
  const cg::BoxGrid grid({0.0, 2, 2.0, 2.0, false}, {0.0, 1, 2.0, 2.0, false},
                         {0.0, 1, 2.0, 2.0, false});
  // Central repulsive forces: f = k (r_i - r_j).
  const dem::ContactList contacts = {
      contact({0.5, 1.0, 1.0}, {2.0, 1.0, 0.0}, {1.0, 0.5, 0.0}),   // k = 2, box 0
      contact({1.5, 0.2, 1.8}, {0.0, -3.0, 3.0}, {0.0, -0.5, 0.5}), // k = 6, box 0
      contact({3.0, 1.0, 1.0}, {1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}),   // k = 1, box 1
      contact({5.0, 1.0, 1.0}, {9.0, 9.0, 9.0}, {1.0, 1.0, 1.0}),   // outside the grid
  };
  cg::MomentAccumulator acc(grid);
  for (int s = 0; s < 2; ++s) {  // the same contacts in 2 samples: the average is one sample
    acc.addContacts(contacts);
    acc.endSample();
  }
  const cg::Fields f = cg::computeFields(grid, acc.sums(), 2.0);
  // Box 0: [2 b1 b1 + 6 b2 b2] / 8 with b1 = (1, .5, 0), b2 = (0, -.5, .5):
  //   xx = 2/8, xy = 2 x .5/8 = 1/8, yy = (2 x .25 + 6 x .25)/8 = 1/4,
  //   yz = 6 x (-.25)/8 = -3/16, zz = 6 x .25/8 = 3/16, xz = 0.
  const double box0[9] = {0.25, 0.125, 0.0, 0.125, 0.25, -0.1875, 0.0, -0.1875, 0.1875};
  // Box 1: 1 x (1,0,0)(1,0,0) / 8.
  const double box1[9] = {0.125, 0, 0, 0, 0, 0, 0, 0, 0};
  for (int k = 0; k < 9; ++k) {
    EXPECT_NEAR(f.stress_collisional[k], box0[k], 1e-15);
    EXPECT_NEAR(f.stress_collisional[9 + k], box1[k], 1e-15);
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_DOUBLE_EQ(f.stress_collisional[3 * i + j], f.stress_collisional[3 * j + i]);
  EXPECT_GT(f.stress_collisional[0] + f.stress_collisional[4] + f.stress_collisional[8], 0.0);
  EXPECT_DOUBLE_EQ(acc.sums()[cg::moment::kContacts], 4.0);  // 2 contacts x 2 samples in box 0
}

TEST(CollisionalStress, TangentialForceGivesAnAsymmetricTensor) {
  const cg::BoxGrid grid({0.0, 1, 1.0, 1.0, false}, {0.0, 1, 1.0, 1.0, false},
                         {0.0, 1, 1.0, 1.0, false});
  cg::MomentAccumulator acc(grid);
  // Branch along x, force along y (pure friction): only f_y b_x = 0.4 x 1.
  acc.addContacts({contact({0.5, 0.5, 0.5}, {0.0, 0.4, 0.0}, {1.0, 0.0, 0.0})});
  acc.endSample();
  const cg::Fields f = cg::computeFields(grid, acc.sums(), 1.0);
  EXPECT_DOUBLE_EQ(f.stress_collisional[3 * 1 + 0], 0.4);  // sigma_yx = f_y b_x / V_b
  EXPECT_DOUBLE_EQ(f.stress_collisional[3 * 0 + 1], 0.0);  // sigma_xy = f_x b_y = 0
}

TEST(CollisionalStress, ContactsWithoutParticlesLeaveStreamingNaNButCollisionalDefined) {
  const cg::BoxGrid grid({0.0, 1, 1.0, 1.0, false}, {0.0, 1, 1.0, 1.0, false},
                         {0.0, 1, 1.0, 1.0, false});
  cg::MomentAccumulator acc(grid);
  acc.addContacts({contact({0.5, 0.5, 0.5}, {1.0, 0.0, 0.0}, {1.0, 0.0, 0.0})});
  acc.endSample();
  const cg::Fields f = cg::computeFields(grid, acc.sums(), 1.0);
  EXPECT_DOUBLE_EQ(f.stress_collisional[0], 1.0);  // 1 x 1 / 1
  EXPECT_TRUE(std::isnan(f.stress_streaming[0]));  // no particle centre in the box
}
