// The Verlet list equals a brute-force search over all pairs, with periodic images
// and polydispersity.
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "dem/neighbour_list.hpp"
#include "dem/random.hpp"

using namespace dem;

TEST(NeighbourList, EqualsBruteForceWithPeriodicImages) {
  const Domain domain{-6.0, 12.0, 0.0, 7.0};
  Particles p;
  CounterRng rng(42, Stream::InitialFill, 0);
  for (int k = 0; k < 1500; ++k)
    p.add({domain.x_lo + rng.uniform() * domain.x_length, rng.uniform(0.0, 9.0), rng.uniform() * domain.z_length},
          rng.uniform(0.9, 1.1), 1.0, /*is_fixed=*/k < 50);
  const std::vector<std::uint8_t> active(p.size(), 1);
  const double skin = 0.3;
  NeighbourList list;
  list.build(p, active, domain, skin);

  std::set<std::pair<int, int>> expected, found;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.fixed[i]) continue;  // fixed particles carry no list
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (i == j) continue;
      const Vec3 d = domain.separation(p.position(i), p.position(j));
      const double rc = p.radius[i] + p.radius[j] + skin;
      if (dot(d, d) < rc * rc) expected.insert({static_cast<int>(i), static_cast<int>(j)});
    }
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) found.insert({static_cast<int>(i), list.neighbours()[k]});
  }
  EXPECT_GT(expected.size(), 1500u);  // the test is not vacuous
  EXPECT_EQ(found, expected);
  // every pair crossing the periodic x boundary is present (images work)
  int crossing = 0;
  for (auto [i, j] : expected) crossing += std::fabs(p.x[i] - p.x[j]) > 6.0;
  EXPECT_GT(crossing, 0);
}

TEST(NeighbourList, RebuildNeededOnlyAfterHalfTheSkin) {
  const Domain domain{0.0, 10.0, 0.0, 10.0};
  Particles p;
  for (int k = 0; k < 5; ++k) p.add({1.0 + 2 * k, 1.0, 5.0}, 1.0, 1.0);
  const std::vector<std::uint8_t> active(p.size(), 1);
  NeighbourList list;
  list.build(p, active, domain, 0.4);
  p.x[2] += 0.19;  // below skin/2 = 0.2
  EXPECT_FALSE(list.needsRebuild(p, active));
  p.x[2] += 0.02;  // now 0.21
  EXPECT_TRUE(list.needsRebuild(p, active));
}
