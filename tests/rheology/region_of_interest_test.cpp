#include "rheology/region_of_interest.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

// A column y_j = j + 0.5 (j < 40), nx = 4: dense (phi 0.6) up to y = 28, falling
// linearly to 0 at y = 32, so half the bulk value (0.3) is reached at y = 30 exactly;
// the two lowest rows sit inside a base (phi 0.1) and must not be taken as the surface.
// Alternate columns carry +-10 % so that only the x-average is smooth.
struct Column {
  std::vector<double> heights;
  std::vector<double> phi;
  std::size_t nx = 4;
};

Column syntheticColumn() {
  Column c;
  for (int j = 0; j < 40; ++j) {
    const double y = j + 0.5;
    double phi = y < 28.0 ? 0.6 : std::max(0.0, 0.6 * (32.0 - y) / 4.0);
    if (j < 2) phi = 0.1;
    c.heights.push_back(y);
    for (std::size_t i = 0; i < c.nx; ++i) c.phi.push_back(phi * (i % 2 == 0 ? 1.1 : 0.9));
  }
  return c;
}

TEST(RegionOfInterest, FreeSurfaceIsWhereTheAveragedPhiFallsToHalfItsBulkValue) {
  const Column c = syntheticColumn();
  // phi(29.5) = 0.375, phi(30.5) = 0.225: linear interpolation to 0.3 gives 30.0.
  EXPECT_NEAR(rheology::locateFreeSurface(c.heights, c.phi, c.nx), 30.0, 1e-12);
}

TEST(RegionOfInterest, BinAndInclineMasksKeepTheirClearances) {
  const Column c = syntheticColumn();
  const double surface = 30.0;
  const auto bin = rheology::regionOfInterestMask(c.heights, c.nx, 0.0, surface,
                                                  rheology::defaultRegionOfInterest(rheology::FlowSystem::kBin));
  // bin: 0 + 5 < y < 30 - 9 keeps y = 5.5 .. 20.5, 16 rows of 4 points.
  int inside = 0;
  for (auto v : bin) inside += static_cast<int>(v);
  EXPECT_EQ(inside, 16 * 4);
  EXPECT_EQ(bin[5 * c.nx], 1);   // y = 5.5
  EXPECT_EQ(bin[4 * c.nx], 0);   // y = 4.5
  EXPECT_EQ(bin[20 * c.nx + 3], 1);  // y = 20.5
  EXPECT_EQ(bin[21 * c.nx], 0);  // y = 21.5
  // incline, base top 1.2: 6.2 < y < 24 keeps y = 6.5 .. 23.5, 18 rows.
  const auto incline = rheology::regionOfInterestMask(
      c.heights, c.nx, 1.2, surface, rheology::defaultRegionOfInterest(rheology::FlowSystem::kIncline));
  inside = 0;
  for (auto v : incline) inside += static_cast<int>(v);
  EXPECT_EQ(inside, 18 * 4);
  EXPECT_EQ(incline[6 * c.nx], 1);  // y = 6.5
  EXPECT_EQ(incline[5 * c.nx], 0);  // y = 5.5
}

TEST(RegionOfInterest, CustomClearancesAndBadInput) {
  const Column c = syntheticColumn();
  const auto mask = rheology::regionOfInterestMask(c.heights, c.nx, 0.0, 30.0, {2.0, 3.0});
  // 2 < y < 27 keeps y = 2.5 .. 26.5, 25 rows.
  int inside = 0;
  for (auto v : mask) inside += static_cast<int>(v);
  EXPECT_EQ(inside, 25 * 4);
  EXPECT_THROW(rheology::regionOfInterestMask(c.heights, c.nx, 0.0, 30.0, {-1.0, 3.0}), std::invalid_argument);
  EXPECT_THROW(rheology::parseFlowSystem("silo"), std::invalid_argument);
  EXPECT_EQ(rheology::parseFlowSystem("incline"), rheology::FlowSystem::kIncline);
  // A grid that ends inside the bed has no surface on it.
  const std::vector<double> low_heights(c.heights.begin(), c.heights.begin() + 20);
  const std::vector<double> low_phi(c.phi.begin(), c.phi.begin() + 20 * c.nx);
  EXPECT_THROW(rheology::locateFreeSurface(low_heights, low_phi, c.nx), std::runtime_error);
}

}  // namespace
