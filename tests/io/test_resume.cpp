// Reliability of `simulate`: a run killed with SIGKILL and started again with the same
// command resumes from its last checkpoint, and the finished run equals an
// uninterrupted one; a planted blow-up stops with the guard's message.
#include <gtest/gtest.h>

#include "scratch_dir.hpp"
#include "small_bin.hpp"
#include "small_incline.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "dem/sanity_guard.hpp"
#include "dem/systems.hpp"
#include "io/config_json.hpp"
#include "io/h5_file.hpp"
#include "io/manifest.hpp"

using nlohmann::json;

namespace {

const std::string kSimulate = std::string(GR_BINARY_DIR) + "/bin/simulate";

std::string tinyConfig() {
  json j = smallBin(400, 30000, 1.0);
  j["run"]["frame_interval_steps"] = 10000;
  const std::string path = scratch() + "/resume.json";
  std::ofstream(path) << j.dump(2);
  return path;
}

// Runs `simulate ARGS KILLED`, kills it with SIGKILL after its second checkpoint, then
// runs the same command again; returns what the second run wrote to stderr.
std::string killAndResume(const std::string& args, const std::string& killed) {
  const std::string dir = scratch();
  for (const std::string& stale : {killed, killed + ".checkpoint.h5", killed.substr(0, killed.size() - 3) + ".manifest.json"})
    std::filesystem::remove(stale);  // from an earlier run of this test
  const std::string script = "bash -c '" + kSimulate + args + killed + " & pid=$!; n=0; " +
                             "while [ $n -lt 2 ]; do if [ -f " + killed + ".checkpoint.h5 ]; then n=$((n+1)); " +
                             "mv " + killed + ".checkpoint.h5 " + killed + ".seen.h5; fi; sleep 0.01; done; " +
                             "mv " + killed + ".seen.h5 " + killed + ".checkpoint.h5; kill -9 $pid; wait $pid; true'";
  EXPECT_EQ(std::system(script.c_str()), 0);
  EXPECT_FALSE(std::filesystem::exists(killed)) << "the killed run must not leave a finished-looking file";
  EXPECT_TRUE(std::filesystem::exists(killed + ".checkpoint.h5"));
  EXPECT_EQ(std::system((kSimulate + args + killed + " 2> " + dir + "/resume.log").c_str()), 0);
  std::ifstream log(dir + "/resume.log");
  return std::string((std::istreambuf_iterator<char>(log)), {});
}

}  // namespace

TEST(Resume, AKilledSpinUpResumesAndStopsWhereAnUninterruptedOneDoes) {
  json j = smallBin(400, 30000, 1.0);
  j["run"]["timeseries_interval_steps"] = 100;
  j["steady"]["window"] = 0.25;
  j["steady"]["check_interval"] = 0.05;
  j["steady"]["max_drift_rate"] = 1.0;
  const std::string config = scratch() + "/spin_resume.json";
  std::ofstream(config) << j.dump(2);
  const std::string dir = scratch();
  const std::string args = " --quiet --until-steady --config " + config + " --seed 0 --checkpoint-interval 4000 --out ";
  ASSERT_EQ(std::system((kSimulate + args + dir + "/spin_whole.h5").c_str()), 0);
  const std::string text = killAndResume(args, dir + "/spin_killed.h5");
  EXPECT_NE(text.find("resuming from"), std::string::npos) << text;
  io::H5Reader a(dir + "/spin_whole.h5"), b(dir + "/spin_killed.h5");
  for (const char* name : {"state/x", "state/vx", "flow/kinetic_energy"})
    EXPECT_EQ(a.readDoubles(name), b.readDoubles(name)) << name;
  const json va = io::readVerifiedManifest(dir + "/spin_whole.manifest.json").extra.at("steadiness");
  const json vb = io::readVerifiedManifest(dir + "/spin_killed.manifest.json").extra.at("steadiness");
  EXPECT_EQ(va.at("steady"), vb.at("steady"));
  EXPECT_EQ(va.at("steady_time"), vb.at("steady_time"));
  EXPECT_EQ(va.at("window"), vb.at("window"));
}

TEST(Resume, AnExtrapolatedSpinUpKilledAfterItsExtrapolationResumesIdentically) {
  // a small layer from rest, its flow scaled once at t = 1 (step 10000); checkpoints
  // every 5500 steps, so the kill after the second falls after the extrapolation (and
  // well before the cap, step 40000), which the resumed run must take from its
  // checkpoint and not make again
  const std::string config = scratch() + "/extrapolated_resume.json";
  std::ofstream(config) << smallExtrapolatedIncline(40000).dump(2);
  const std::string dir = scratch();
  const std::string args = " --quiet --until-steady --config " + config + " --seed 0 --checkpoint-interval 5500 --out ";
  ASSERT_EQ(std::system((kSimulate + args + dir + "/x_whole.h5").c_str()), 0);
  const std::string text = killAndResume(args, dir + "/x_killed.h5");
  EXPECT_NE(text.find("resuming from"), std::string::npos) << text;
  io::H5Reader a(dir + "/x_whole.h5"), b(dir + "/x_killed.h5");
  for (const char* name : {"state/x", "state/vx", "flow/kinetic_energy"})
    EXPECT_EQ(a.readDoubles(name), b.readDoubles(name)) << name;
  const json va = io::readVerifiedManifest(dir + "/x_whole.manifest.json").extra.at("steadiness");
  const json vb = io::readVerifiedManifest(dir + "/x_killed.manifest.json").extra.at("steadiness");
  ASSERT_TRUE(va.at("extrapolated").is_object());
  EXPECT_EQ(va.at("extrapolated"), vb.at("extrapolated"));
  EXPECT_EQ(va.at("window"), vb.at("window"));
}

TEST(Resume, AKilledRunResumesAndEqualsAnUninterruptedOne) {
  const std::string config = tinyConfig();
  const std::string dir = scratch();
  const std::string args = " --quiet --config " + config + " --seed 8 --checkpoint-interval 4000 --out ";
  ASSERT_EQ(std::system((kSimulate + args + dir + "/whole.h5").c_str()), 0);
  // Start, wait for the second checkpoint, kill -9, start again with the same command.
  const std::string killed = dir + "/killed.h5";
  const std::string text = killAndResume(args, killed);
  EXPECT_NE(text.find("resuming from"), std::string::npos) << text;
  EXPECT_FALSE(std::filesystem::exists(killed + ".checkpoint.h5"));  // removed when complete

  io::H5Reader a(dir + "/whole.h5"), b(killed);
  for (const char* name : {"final/position", "final/velocity", "final/angular_velocity", "cg/moments",
                           "profile/counts", "flow/discharged_mass", "flow/kinetic_energy", "frames/1/position"})
    EXPECT_EQ(a.readDoubles(name), b.readDoubles(name)) << name;
  EXPECT_EQ(a.readScalar("flow/mass_rate"), b.readScalar("flow/mass_rate"));
  EXPECT_NO_THROW(io::readVerifiedManifest(dir + "/killed.manifest.json"));
}

TEST(Guard, APlantedOverlapStopsTheRunWithTheGuardsMessage) {
  dem::SimulationConfig c;
  c.particles.count = 200;
  c.bin.width = 10.0;
  c.bin.thickness = 6.0;
  dem::BuiltSystem b = dem::buildSystem(c, 1);
  b.particles.x[1] = b.particles.x[0] + 0.5;  // a 0.5 d overlap with particle 0
  b.particles.y[1] = b.particles.y[0];
  b.particles.z[1] = b.particles.z[0];
  dem::Simulation sim(b.spec, b.particles);
  try {
    dem::checkSanity(sim, dem::GuardLimits{}, 1.0);
    ADD_FAILURE() << "the overlap was not caught";
  } catch (const dem::BlowUpError& e) {
    EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("step 0"), std::string::npos) << e.what();
  }
  dem::BuiltSystem ok = dem::buildSystem(c, 1);
  dem::Simulation fine(ok.spec, ok.particles);
  EXPECT_NO_THROW(dem::checkSanity(fine, dem::GuardLimits{}, 1.0));
}

TEST(Guard, ANonFiniteVelocityIsCaught) {
  dem::SimulationConfig c;
  c.particles.count = 100;
  c.bin.width = 10.0;
  c.bin.thickness = 6.0;
  dem::BuiltSystem b = dem::buildSystem(c, 2);
  b.particles.vy[5] = std::nan("");
  dem::Simulation sim(b.spec, b.particles);
  EXPECT_THROW(dem::checkSanity(sim, dem::GuardLimits{}, 1.0), dem::BlowUpError);
}
