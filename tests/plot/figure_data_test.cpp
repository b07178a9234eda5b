// Figure data on a small known rheology file: the ROI table keeps region points with
// finite values that pass the se filter, one gnuplot index per case; a map is one
// block per row.
#include "plot/figure_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "io/h5_file.hpp"

namespace {

// A 2 x 2 grid (x fastest): point 3 lies outside the region of interest, point 1 has a
// 50 % standard error.
std::string writeCase(const std::string& name, double angle) {
  const std::string path = testing::TempDir() + "/gr_plot_" + name + ".h5";
  io::H5Writer w(path);
  w.writeString("system", "incline");
  w.writeString("config", "{\"incline\": {\"angle_deg\": " + std::to_string(angle) + "}}");
  w.writeInts("roi", {1, 1, 1, 0}, {2, 2});
  w.writeScalar("free_surface", 3.5);
  w.writeDoubles("grid/x", {0.5, 1.5}, {2});
  w.writeDoubles("grid/y", {2.0, 3.0}, {2});
  w.writeDoubles("mean/I", {0.1, 0.2, std::nan(""), 0.4}, {2, 2});
  w.writeDoubles("stderr/I", {0.001, 0.1, 0.001, 0.001}, {2, 2});
  w.writeDoubles("mean/mu", {0.3, 0.4, 0.5, 0.6}, {2, 2});
  w.writeDoubles("stderr/mu", {0.003, 0.004, 0.005, 0.006}, {2, 2});
  w.close();
  return path;
}

TEST(FigureData, RoiTableKeepsFilteredRegionPointsPerCase) {
  const std::string a = writeCase("a", 19.5), b = writeCase("b", 22.5);
  const std::string text = plot::roiTableText({a, b}, {"I", "mu"}, {{"I", 0.2}});
  std::istringstream lines(text);
  std::string line;
  std::vector<std::string> rows;
  while (std::getline(lines, line))
    if (!line.empty() && line[0] != '#') rows.push_back(line);
  // point 0 of each case: point 1 fails the filter (0.1/0.2 = 50 %), point 2 has I NaN,
  // point 3 is outside the region
  ASSERT_EQ(rows.size(), 2u) << text;
  EXPECT_EQ(rows[0], "0.1 0.001 0.3 0.003 19.5");
  EXPECT_EQ(rows[1], "0.1 0.001 0.3 0.003 22.5");
  EXPECT_NE(text.find("0.003 19.5\n\n\n# case 22.5"), std::string::npos) << text;  // a gnuplot index per case
  EXPECT_NE(plot::roiTableText({a}, {"I"}, {}).find("\n0.2 0.1 19.5\n"), std::string::npos);  // no filter: kept
}

TEST(FigureData, MapIsOneBlockPerRowAndNaNOutsideTheRegion) {
  const std::string a = writeCase("map", 20.0);
  const std::string text = plot::quantityMapText(a, "mu", true);
  EXPECT_NE(text.find("0.5 2 0.3\n1.5 2 0.4\n\n0.5 3 0.5\n1.5 3 NaN\n\n"), std::string::npos) << text;
  EXPECT_THROW(plot::quantityMapText(a, "phi", false), std::runtime_error);
  // the region's box centres +- half a spacing
  EXPECT_NE(plot::roiExtentText(a).find("roi_x_min = 0\nroi_x_max = 2\nroi_y_min = 1.5\nroi_y_max = 3.5\nfree_surface = 3.5\n"),
            std::string::npos)
      << plot::roiExtentText(a);
}

}  // namespace
