// The Verlet list equals a brute-force search over all pairs, with periodic images
// and polydispersity.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>

#include "dem/neighbour_list.hpp"
#include "dem/random.hpp"
#include "dem/spatial_order.hpp"

using namespace dem;

namespace {

// Every mobile neighbour of an owner in chunk c lies in chunk c or c + 1, and the
// chunks cover the particles in order: owners of one parity never write to the same
// sphere.
void expectChunksKeepWritesApart(const Particles& p, const NeighbourList& list) {
  ASSERT_GE(list.chunkCount(), 2u);
  EXPECT_EQ(list.chunkBegin(0), 0u);
  EXPECT_EQ(list.chunkBegin(list.chunkCount()), p.size());
  std::vector<std::size_t> chunk_of(p.size());
  for (std::size_t c = 0; c < list.chunkCount(); ++c) {
    ASSERT_LE(list.chunkBegin(c), list.chunkBegin(c + 1));
    for (std::size_t i = list.chunkBegin(c); i < list.chunkBegin(c + 1); ++i) chunk_of[i] = c;
  }
  std::size_t checked = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
      const std::size_t j = static_cast<std::size_t>(list.neighbours()[k]);
      if (p.fixed[j]) continue;
      EXPECT_TRUE(chunk_of[j] == chunk_of[i] || chunk_of[j] == chunk_of[i] + 1) << i << " " << j;
      ++checked;
    }
  EXPECT_GT(checked, 0u);
}

}  // namespace

TEST(NeighbourList, EqualsBruteForceWithPeriodicImages) {
  const Domain domain{-6.0, 12.0, 0.0, 7.0};
  Particles p;
  CounterRng rng(42, Stream::InitialFill, 0);
  for (int k = 0; k < 1500; ++k)
    p.add({domain.x_lo + rng.uniform() * domain.x_length, rng.uniform(0.0, 9.0), rng.uniform() * domain.z_length},
          rng.uniform(0.9, 1.1), 1.0, /*is_fixed=*/k < 50);
  std::vector<std::uint8_t> active(p.size(), 1);
  // In random order, and sorted as the engine keeps them (the search then skips the
  // runs of cells that can add no pair). 0.3: the usual case; 1.2: over 32 owned pairs
  // per particle, so the search runs again with longer rows.
  for (const bool sorted : {false, true}) {
  if (sorted) reorder(spatialOrder(p, active, domain, 1.3), p, active);
  for (const double skin : {0.3, 1.2}) {
  SCOPED_TRACE(std::string(sorted ? "sorted, skin " : "random order, skin ") + std::to_string(skin));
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
  }
  // The half list holds each pair once, under its owner; both directions together
  // must be the brute-force set, with no pair listed twice.
  std::size_t slots = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
      const int j = list.neighbours()[k];
      EXPECT_TRUE(p.fixed[j] || static_cast<std::size_t>(j) > i);  // the owner is the lower mobile index
      found.insert({static_cast<int>(i), j});
      if (!p.fixed[j]) found.insert({j, static_cast<int>(i)});
      ++slots;
    }
  }
  EXPECT_GT(expected.size(), 1500u);  // the test is not vacuous
  EXPECT_EQ(found, expected);
  std::size_t mobile_pairs = 0;  // a mobile-mobile pair is in `expected` twice, a mobile-fixed pair once
  for (auto [i, j] : expected) mobile_pairs += p.fixed[j] ? 2 : 1;
  EXPECT_EQ(2 * slots, mobile_pairs);
  expectChunksKeepWritesApart(p, list);
  // every pair crossing the periodic x boundary is present (images work)
  int crossing = 0;
  for (auto [i, j] : expected) crossing += std::fabs(p.x[i] - p.x[j]) > 6.0;
  EXPECT_GT(crossing, 0);
  std::size_t longest = 0;
  for (std::size_t i = 0; i < p.size(); ++i) longest = std::max(longest, list.end(i) - list.begin(i));
  if (skin > 1.0) {
    EXPECT_GT(longest, 32u);  // the longer rows were needed
  }
  }
  }
}

// Sorted by height, as the engine keeps them, the chunks are thin (about a layer
// each), so a force pass has many tasks of each parity to share among threads.
TEST(NeighbourList, ChunksOfASortedPackingAreThinAndKeepWritesApart) {
  const Domain domain{0.0, 12.0, 0.0, 8.0};
  Particles p;
  CounterRng rng(7, Stream::InitialFill, 0);
  for (int k = 0; k < 3000; ++k)
    p.add({rng.uniform() * domain.x_length, rng.uniform(0.0, 40.0), rng.uniform() * domain.z_length},
          rng.uniform(0.9, 1.1), 1.0, /*is_fixed=*/k < 100);
  std::vector<std::uint8_t> active(p.size(), 1);
  reorder(spatialOrder(p, active, domain, 1.3), p, active);
  NeighbourList list;
  list.build(p, active, domain, 0.2);
  expectChunksKeepWritesApart(p, list);
  EXPECT_GE(list.chunkCount(), 10u);  // 40 high, a chunk about 2 layers of 1.3
}
