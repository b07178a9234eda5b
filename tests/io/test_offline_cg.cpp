// The offline path: coarse-graining the stored frames of a run again, with the run's
// own box width and frames at its sampling steps, gives the in-simulation sums to
// round-off.
#include <gtest/gtest.h>

#include "scratch_dir.hpp"
#include "small_bin.hpp"

#include <filesystem>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "io/config_json.hpp"
#include "io/h5_file.hpp"

TEST(OfflineCoarseGraining, FramesGiveTheInSimulationSums) {
  // samples at steps 500, 1000, ..., 8000: the frame steps
  nlohmann::json j = smallBin(300, 8000, 0.05);
  j["run"]["sample_interval_steps"] = 500;
  j["run"]["frame_interval_steps"] = 500;
  const std::string dir = scratch();
  const std::string config = dir + "/offline.json";
  std::ofstream(config) << j.dump(2);
  const std::string exe = std::string(GR_BINARY_DIR) + "/bin/";
  ASSERT_EQ(std::system((exe + "simulate --quiet --config " + config + " --seed 3 --out " + dir + "/run2.h5").c_str()), 0);
  ASSERT_EQ(std::system((exe + "coarse-grain-frames " + dir + "/run2.manifest.json --out " + dir + "/again2.h5 2>/dev/null").c_str()), 0);
  io::H5Reader run2(dir + "/run2.h5"), again2(dir + "/again2.h5");
  EXPECT_EQ(run2.readScalar("cg/samples"), 16.0);  // 8000 / 500 samples, one per frame
  ASSERT_EQ(again2.readScalar("cg/samples"), 16.0);
  const std::vector<double> a = run2.readDoubles("cg/moments"), b = again2.readDoubles("cg/moments");
  ASSERT_EQ(a.size(), b.size());
  double worst = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    worst = std::max(worst, std::fabs(a[k] - b[k]));
    scale = std::max(scale, std::fabs(a[k]));
  }
  EXPECT_GT(scale, 1.0);               // the sums are not empty
  EXPECT_LT(worst, 1e-9 * scale);      // equal to round-off
  EXPECT_EQ(run2.readDoubles("profile/counts"), again2.readDoubles("profile/counts"));
}
