// Members branched from one state (dem/branching.hpp): each seed perturbs the
// velocities its own way, reproducibly, and leaves the fixed base and parked spheres alone.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/branching.hpp"

namespace {

dem::Particles threeSpheres() {
  dem::Particles p;
  p.add({0, 0, 0}, 1.0, 1.0, /*is_fixed=*/true);
  p.add({2, 0, 0}, 1.0, 1.0);
  p.add({4, 0, 0}, 1.0, 1.0);
  p.vx[1] = 1.0;
  return p;
}

}  // namespace

TEST(Branching, EachSeedPerturbsReproduciblyAndOnlyTheMobileActiveSpheres) {
  const std::vector<std::uint8_t> active{1, 1, 0};  // sphere 2 parked for re-insertion
  dem::Particles a = threeSpheres(), b = threeSpheres(), c = threeSpheres();
  dem::perturbVelocities(a, active, 7, 1e-3);
  dem::perturbVelocities(b, active, 7, 1e-3);
  dem::perturbVelocities(c, active, 8, 1e-3);
  EXPECT_EQ(a.vx, b.vx);
  EXPECT_EQ(a.vy, b.vy);
  EXPECT_NE(a.vx[1], c.vx[1]);
  EXPECT_EQ(a.vx[0], 0.0);  // fixed
  EXPECT_EQ(a.vy[2], 0.0);  // parked
  // the perturbation is of the size asked for: |dv| of a few noise at most
  const double dv = std::hypot(a.vx[1] - 1.0, a.vy[1], a.vz[1]);
  EXPECT_GT(dv, 0.0);
  EXPECT_LT(dv, 6e-3);
  dem::Particles zero = threeSpheres();
  dem::perturbVelocities(zero, active, 7, 0.0);
  EXPECT_EQ(zero.vx[1], 1.0);
}
