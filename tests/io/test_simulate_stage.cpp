// The simulate executable: bad input gives its message and a non-zero exit; a small
// run writes its files and a manifest that verifies; 1 and 2 threads give the same
// output.
#include <gtest/gtest.h>

#include "scratch_dir.hpp"
#include "small_bin.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "io/config_json.hpp"
#include "io/h5_file.hpp"
#include "io/manifest.hpp"

using nlohmann::json;

namespace {

const std::string kSimulate = std::string(GR_BINARY_DIR) + "/bin/simulate";

json tinyBin() { return smallBin(300, 4000, 0.2); }

std::string writeConfig(const json& j, const std::string& name) {
  const std::string path = scratch() + "/" + name;
  std::ofstream(path) << j.dump(2);
  return path;
}

// Runs a command; returns its exit status and puts stderr in `err`.
int run(const std::string& command, std::string* err = nullptr) {
  const std::string log = scratch() + "/stderr.txt";
  const int status = std::system((command + " 2> " + log).c_str());
  if (err) {
    std::ifstream in(log);
    err->assign(std::istreambuf_iterator<char>(in), {});
  }
  return WEXITSTATUS(status);
}

}  // namespace

TEST(SimulateStage, BadConfigStopsWithTheKeyAndANonZeroExit) {
  json j = tinyBin();
  j["bin"]["outlet_width"] = 12.0;  // >= W = 10
  const std::string config = writeConfig(j, "bad.json");
  const std::string out = scratch() + "/bad.h5";
  std::string err;
  EXPECT_EQ(run(kSimulate + " --config " + config + " --seed 1 --out " + out, &err), 1);
  EXPECT_NE(err.find("bin.outlet_width = 12"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(out + ".tmp"));
  EXPECT_EQ(run(kSimulate + " --config " + config + " --seed 1 --out " + out + " --bogus", &err), 2);
  EXPECT_NE(err.find("unknown option --bogus"), std::string::npos);
  EXPECT_EQ(run(kSimulate + " --config " + config + " --seed -3 --out " + out, &err), 2);
  EXPECT_EQ(run(kSimulate + " --help > /dev/null"), 0);
}

TEST(SimulateStage, ASmallRunWritesVerifiedOutputsIndependentOfThreads) {
  const std::string config = writeConfig(tinyBin(), "tiny.json");
  const std::string dir = scratch();
  ASSERT_EQ(run(kSimulate + " --quiet --config " + config + " --seed 4 --threads 1 --out " + dir + "/one.h5"), 0);
  ASSERT_EQ(run(kSimulate + " --quiet --config " + config + " --seed 4 --threads 2 --out " + dir + "/two.h5"), 0);
  const io::Manifest m = io::readVerifiedManifest(dir + "/one.manifest.json");
  EXPECT_EQ(m.stage, "simulate");
  EXPECT_EQ(m.seed, 4);
  EXPECT_EQ(m.config.at("bin").at("outlet_width"), 4.0);
  io::H5Reader one(dir + "/one.h5"), two(dir + "/two.h5");
  EXPECT_EQ(one.readDoubles("final/position"), two.readDoubles("final/position"));
  EXPECT_EQ(one.readDoubles("cg/moments"), two.readDoubles("cg/moments"));
  EXPECT_EQ(one.readDoubles("flow/kinetic_energy"), two.readDoubles("flow/kinetic_energy"));
  // sampled from t = 0.2 every 100 steps to t = 0.4: 2000/100 + 1 samples
  EXPECT_EQ(one.readScalar("cg/samples"), 21.0);
}
