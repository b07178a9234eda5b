#include "cg/box_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace {

// Reference membership: every box of the grid, |p - x_b| <= w/2 per axis with
// the minimum image on periodic axes.
std::vector<cg::BoxHit> bruteForce(const cg::BoxGrid& grid, const std::array<double, 3>& p) {
  std::vector<cg::BoxHit> hits;
  for (std::size_t iz = 0; iz < grid.z().count; ++iz)
    for (std::size_t iy = 0; iy < grid.y().count; ++iy)
      for (std::size_t ix = 0; ix < grid.x().count; ++ix) {
        const std::size_t at[3] = {ix, iy, iz};
        std::array<double, 3> d{};
        bool inside = true;
        for (int a = 0; a < 3; ++a) {
          const cg::GridAxis& g = grid.axis(a);
          d[a] = p[a] - g.centre(at[a]);
          if (g.periodic) d[a] -= g.period() * std::round(d[a] / g.period());
          inside = inside && std::abs(d[a]) <= 0.5 * g.width;
        }
        if (inside) hits.push_back({grid.index(ix, iy, iz), d});
      }
  return hits;
}

void expectSameHits(std::vector<cg::BoxHit> a, std::vector<cg::BoxHit> b) {
  auto byBox = [](const cg::BoxHit& l, const cg::BoxHit& r) { return l.box < r.box; };
  std::sort(a.begin(), a.end(), byBox);
  std::sort(b.begin(), b.end(), byBox);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].box, b[k].box);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[k].offset[i], b[k].offset[i], 1e-12);
  }
}

void checkAgainstBruteForce(const cg::BoxGrid& grid, unsigned seed, std::size_t* total_hits) {
  std::mt19937_64 rng(seed);
  // Points well outside the grid too, so wrapping and rejection are exercised.
  std::uniform_real_distribution<double> ux(-25.0, 25.0), uy(-2.0, 8.0), uz(-10.0, 18.0);
  std::vector<cg::BoxHit> hits;
  for (int k = 0; k < 3000; ++k) {
    const std::array<double, 3> p = {ux(rng), uy(rng), uz(rng)};
    cg::boxesContaining(grid, p, hits);
    *total_hits += hits.size();
    expectSameHits(hits, bruteForce(grid, p));
  }
}

}  // namespace

TEST(BoxGrid, OverlappingBoxesWithPeriodicWrapMatchBruteForce) {
  // h = 0.5 < w = 1.2: a point lies in 2 or 3 boxes per axis.
  const cg::BoxGrid grid({-15.0, 60, 0.5, 1.2, true}, {0.0, 12, 0.5, 1.2, false},
                         {0.0, 16, 0.5, 1.2, true});
  std::size_t hits = 0;
  checkAgainstBruteForce(grid, 1, &hits);
  EXPECT_GT(hits, 3000u);  // overlap really happened: more hits than points
}

TEST(BoxGrid, GappedBoxesMatchBruteForce) {
  // h = 1 > w = 0.6: some points fall between boxes.
  const cg::BoxGrid grid({-15.0, 30, 1.0, 0.6, true}, {0.0, 6, 1.0, 0.6, false},
                         {0.0, 8, 1.0, 0.6, true});
  std::size_t hits = 0;
  checkAgainstBruteForce(grid, 2, &hits);
  EXPECT_LT(hits, 3000u);  // w/h = 0.6 per axis: about 0.6^3 x 3000 x (6/10 in y) hits
}

TEST(BoxGrid, TiledFastPathGivesTheOneBruteForceBox) {
  const cg::BoxGrid grid({-15.0, 30, 1.0, 1.0, true}, {0.0, 6, 1.0, 1.0, false},
                         {0.0, 8, 1.0, 1.0, true});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(-40.0, 40.0), uy(-1.0, 7.0), uz(-9.0, 17.0);
  for (int k = 0; k < 3000; ++k) {
    const std::array<double, 3> p = {ux(rng), uy(rng), uz(rng)};
    const auto reference = bruteForce(grid, p);  // exactly one box unless outside in y
    cg::AxisHit hx, hy, hz;
    const bool inside = grid.tiledHit(0, p[0], hx) && grid.tiledHit(1, p[1], hy) &&
                        grid.tiledHit(2, p[2], hz);
    ASSERT_EQ(inside, reference.size() == 1) << "y = " << p[1];
    if (!inside) continue;
    EXPECT_EQ(grid.index(hx.box, hy.box, hz.box), reference[0].box);
    EXPECT_NEAR(hx.offset, reference[0].offset[0], 1e-12);
    EXPECT_NEAR(hy.offset, reference[0].offset[1], 1e-12);
    EXPECT_NEAR(hz.offset, reference[0].offset[2], 1e-12);
  }
}

TEST(BoxGrid, TiledTieGoesToTheUpperBox) {
  const cg::BoxGrid grid({0.0, 4, 1.0, 1.0, true}, {0.0, 4, 1.0, 1.0, false},
                         {0.0, 4, 1.0, 1.0, true});
  cg::AxisHit hit;
  ASSERT_TRUE(grid.tiledHit(1, 2.0, hit));
  EXPECT_EQ(hit.box, 2u);            // face y = 2 between boxes 1 and 2: floor(2/1) = 2
  EXPECT_DOUBLE_EQ(hit.offset, -0.5);  // 2 - centre 2.5
  ASSERT_TRUE(grid.tiledHit(0, 4.0, hit));
  EXPECT_EQ(hit.box, 0u);            // x = 4 wraps to 0 on the period 4
}

TEST(BoxGrid, ZAveragedGridHasOneBoxOfTheSummedVolume) {
  const cg::BoxGrid grid({-15.0, 30, 1.0, 1.0, true}, {0.0, 40, 1.0, 1.0, false},
                         {0.0, 8, 1.0, 1.0, true});
  const cg::BoxGrid flat = grid.zAveraged();
  EXPECT_EQ(flat.z().count, 1u);
  EXPECT_DOUBLE_EQ(flat.boxVolume(), 8.0);   // n_z w^3 = 8 x 1
  EXPECT_DOUBLE_EQ(flat.z().centre(0), 4.0); // middle of [0, 8)
}

TEST(BoxGrid, RejectsBadAxes) {
  EXPECT_THROW(cg::BoxGrid({0.0, 0, 1.0, 1.0, false}, {0.0, 1, 1.0, 1.0, false},
                           {0.0, 1, 1.0, 1.0, false}),
               std::invalid_argument);  // count 0
  EXPECT_THROW(cg::BoxGrid({0.0, 2, 1.0, 1.0, false}, {0.0, 1, -1.0, 1.0, false},
                           {0.0, 1, 1.0, 1.0, false}),
               std::invalid_argument);  // negative spacing
  EXPECT_THROW(cg::BoxGrid({0.0, 2, 1.0, 2.0, true}, {0.0, 1, 1.0, 1.0, false},
                           {0.0, 1, 1.0, 1.0, false}),
               std::invalid_argument);  // periodic width 2 = period 2 x 1
}
