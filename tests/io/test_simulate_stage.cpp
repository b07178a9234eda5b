// The simulate executable: bad input gives its message and a non-zero exit; a small
// run writes its files and a manifest that verifies; 1 and 2 threads give the same
// output.
#include <gtest/gtest.h>

#include <cmath>

#include "scratch_dir.hpp"
#include "small_bin.hpp"
#include "small_incline.hpp"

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
  // which build wrote it: the executable's own hash, and the tree's commit read as it ran
  EXPECT_EQ(m.executable_sha256, io::sha256File(kSimulate));
  EXPECT_FALSE(m.version.empty());
  const json extra = m.extra;
  EXPECT_EQ(extra.at("simd_path").get<std::string>().empty(), false) << "the kernels' path is recorded";
  io::H5Reader one(dir + "/one.h5"), two(dir + "/two.h5");
  EXPECT_EQ(one.readDoubles("final/position"), two.readDoubles("final/position"));
  EXPECT_EQ(one.readDoubles("cg/moments"), two.readDoubles("cg/moments"));
  EXPECT_EQ(one.readDoubles("flow/kinetic_energy"), two.readDoubles("flow/kinetic_energy"));
  // sampled from t = 0.2 every 100 steps to t = 0.4: 2000/100 + 1 samples
  EXPECT_EQ(one.readScalar("cg/samples"), 21.0);
}

TEST(SimulateStage, MalformedNumbersAndAMissingOutputFolderAreRefusedBeforeTheRun) {
  const std::string config = writeConfig(tinyBin(), "tiny_numbers.json");
  const std::string out = scratch() + "/numbers.h5";
  std::string err;
  EXPECT_EQ(run(kSimulate + " --config " + config + " --seed 1.5 --out " + out, &err), 2);
  EXPECT_NE(err.find("--seed = '1.5' is not a whole integer"), std::string::npos) << err;
  EXPECT_EQ(run(kSimulate + " --config " + config + " --seed 1 --threads 2x --out " + out, &err), 2);
  EXPECT_NE(err.find("--threads = '2x'"), std::string::npos) << err;
  EXPECT_EQ(run(kSimulate + " --config " + config + " --seed 1 --out " + scratch() + "/no/such/dir/run.h5", &err), 2);
  EXPECT_NE(err.find("does not exist"), std::string::npos) << err;
}

TEST(SimulateStage, ASpinUpStopsSteadyAndMembersBranchFromItsState) {
  // smoke's loose criterion (steady.window 5 is too long for this bin: use 0.5 s windows)
  json j = smallBin(300, 20000, 0.2);
  j["steady"]["window"] = 0.5;
  j["steady"]["check_interval"] = 0.1;
  j["run"]["timeseries_interval_steps"] = 200;
  j["steady"]["max_drift_rate"] = 1.0;  // 100 % per unit time: steady at the first check
  j["bin"]["outlet_width"] = 0.0;        // closed: no discharge to judge in so short a run
  const std::string config = writeConfig(j, "spin.json");
  const std::string dir = scratch();
  std::string err;
  ASSERT_EQ(run(kSimulate + " --quiet --until-steady --config " + config + " --seed 0 --out " + dir + "/spin.h5", &err), 0)
      << err;
  const io::Manifest spin = io::readVerifiedManifest(dir + "/spin.manifest.json");
  const json& verdict = spin.extra.at("steadiness");
  ASSERT_TRUE(verdict.at("steady").get<bool>()) << verdict.dump();
  const double t_steady = verdict.at("steady_time").get<double>();
  EXPECT_GE(t_steady, 0.5 - 1e-9);  // a whole window after the start at the earliest
  EXPECT_LE(t_steady, 2.0);
  io::H5Reader spin_file(dir + "/spin.h5");
  EXPECT_EQ(spin_file.readScalar("cg/samples"), 0.0);  // a spin-up only watches
  const double t_state = spin_file.readDoubles("state/x").empty() ? -1.0 : spin_file.readDoubles("flow/time").back();
  EXPECT_GE(t_state, t_steady);
  EXPECT_LT(spin_file.readDoubles("flow/time").back(), t_steady + 0.1);  // stopped at the next rebuild

  // two members of the same state: run.steps and the sampling start count from it
  json member = j;
  member["run"]["steps"] = 3000;
  member["run"]["sample_start_time"] = 0.1;
  const std::string member_config = writeConfig(member, "member.json");
  for (const char* seed : {"1", "2"})
    ASSERT_EQ(run(kSimulate + " --quiet --config " + member_config + " --from " + dir + "/spin.manifest.json --seed " +
                      seed + " --out " + dir + "/member" + seed + ".h5", &err), 0) << err;
  const io::Manifest m1 = io::readVerifiedManifest(dir + "/member1.manifest.json");
  const double origin = m1.extra.at("origin_time").get<double>();
  EXPECT_GE(origin, t_steady);
  EXPECT_NEAR(m1.extra.at("window")[0].get<double>(), origin + 0.1, 1e-6);
  EXPECT_NEAR(m1.extra.at("window")[1].get<double>(), origin + 0.3, 1e-6);
  EXPECT_TRUE(m1.extra.at("steadiness").at("spin_up_steady").get<bool>());
  // admitted by its spin-up, whatever its own short window says (kept as a diagnostic)
  EXPECT_TRUE(m1.extra.at("steadiness").at("steady").get<bool>());
  EXPECT_TRUE(m1.extra.at("steadiness").at("own_window_steady").is_boolean());
  bool lists_spin_up = false;
  for (const io::FileRecord& f : m1.inputs) lists_spin_up = lists_spin_up || f.path == dir + "/spin.h5";
  EXPECT_TRUE(lists_spin_up);
  // their own seeds perturb the state differently
  io::H5Reader a(dir + "/member1.h5"), b(dir + "/member2.h5");
  EXPECT_NE(a.readDoubles("final/velocity"), b.readDoubles("final/velocity"));

  // a state of another system is refused, naming the block that differs
  json other = member;
  other["contact"]["friction"] = 0.5;
  const std::string other_config = writeConfig(other, "other.json");
  EXPECT_EQ(run(kSimulate + " --quiet --config " + other_config + " --from " + dir + "/spin.manifest.json --seed 1 --out " +
                    dir + "/other.h5", &err), 1);
  EXPECT_NE(err.find("\"contact\" block differs"), std::string::npos) << err;
}

// A spin-up continued from another angle's steady state (simulate --until-steady --from):
// the angle alone may differ; it starts from that state and lists it among its inputs.
TEST(SimulateStage, ASpinUpContinuesFromANeighbouringAnglesState) {
  json j = smallIncline(20000, 200);
  j["incline"]["angle_deg"] = 20.5;
  j["steady"]["window"] = 0.5;
  j["steady"]["check_interval"] = 0.1;
  j["steady"]["max_drift_rate"] = 1.0;  // 100 % per unit time: the test is about the start
  const std::string dir = scratch();
  std::string err;
  const std::string first = writeConfig(j, "first.json");
  ASSERT_EQ(run(kSimulate + " --quiet --until-steady --config " + first + " --seed 0 --out " + dir + "/a.h5", &err), 0)
      << err;
  const std::string from = " --from " + dir + "/a.manifest.json";
  ASSERT_EQ(run(kSimulate + " --quiet --until-steady --config " + first + " --set incline.angle_deg=21.5" + from +
                    " --seed 0 --out " + dir + "/b.h5", &err), 0)
      << err;
  const io::Manifest a = io::readVerifiedManifest(dir + "/a.manifest.json");
  const io::Manifest b = io::readVerifiedManifest(dir + "/b.manifest.json");
  EXPECT_EQ(b.config.at("incline").at("angle_deg"), 21.5);
  io::H5Reader fa(dir + "/a.h5"), fb(dir + "/b.h5");
  // it starts where the first ended, and records from there (every 200 steps, 0.02)
  const double t0 = fa.readScalar("final/time");
  EXPECT_EQ(b.extra.at("origin_time").get<double>(), t0);
  EXPECT_GE(fb.readDoubles("flow/time").front(), t0 - 1e-9);
  EXPECT_LE(fb.readDoubles("flow/time").front(), t0 + 0.02 + 1e-9);
  bool lists_origin = false;
  for (const io::FileRecord& f : b.inputs) lists_origin = lists_origin || f.path == dir + "/a.h5";
  EXPECT_TRUE(lists_origin);
  EXPECT_NE(b.extra.at("steadiness").at("steady_time").get<double>(), a.extra.at("steadiness").at("steady_time").get<double>());
  // anything but the angle must match: a member's particles differ, it is refused by name
  EXPECT_NE(run(kSimulate + " --quiet --until-steady --config " + first + " --set particles.count=301" + from +
                    " --seed 0 --out " + dir + "/c.h5", &err), 0);
  EXPECT_NE(err.find("\"particles\" block differs"), std::string::npos) << err;
  // and a member (no --until-steady) may not change the angle
  EXPECT_NE(run(kSimulate + " --quiet --config " + first + " --set incline.angle_deg=21.5" + from + " --seed 1 --out " +
                    dir + "/d.h5", &err), 0);
  EXPECT_NE(err.find("\"incline\" block differs"), std::string::npos) << err;
  // a continued spin-up may start with its flow scaled: kinetic energy x F^2
  ASSERT_EQ(run(kSimulate + " --quiet --until-steady --config " + first + " --set incline.angle_deg=21.5" + from +
                    " --scale-flow 1.5 --seed 0 --out " + dir + "/e.h5", &err), 0)
      << err;
  io::H5Reader fe(dir + "/e.h5");
  const double plain = fb.readDoubles("flow/kinetic_energy").front(), scaled = fe.readDoubles("flow/kinetic_energy").front();
  EXPECT_NEAR(scaled / plain, 2.25, 0.1);
  EXPECT_EQ(io::readVerifiedManifest(dir + "/e.manifest.json").extra.at("flow_scale").get<double>(), 1.5);
  // only there, and within its range
  EXPECT_NE(run(kSimulate + " --quiet --until-steady --config " + first + " --scale-flow 1.5 --seed 0 --out " + dir +
                    "/f.h5", &err), 0);
  EXPECT_NE(err.find("--scale-flow needs --until-steady --from"), std::string::npos) << err;
  EXPECT_NE(run(kSimulate + " --quiet --until-steady --config " + first + from + " --scale-flow 0 --seed 0 --out " +
                    dir + "/g.h5", &err), 0);
  EXPECT_NE(err.find("--scale-flow = 0 is out of range"), std::string::npos) << err;
}

TEST(SimulateStage, ASpinUpExtrapolatedOnceScalesItsFlowAndSaysSo) {
  // a small layer accelerating from rest: not close enough to where it heads at
  // 2 windows (t = 1), so its flow is scaled once there by asymptote / fitted value
  const std::string dir = scratch(), config = writeConfig(smallExtrapolatedIncline(15000), "extrapolated.json");
  std::string err;
  ASSERT_EQ(run(kSimulate + " --quiet --until-steady --config " + config + " --seed 0 --out " + dir + "/x.h5", &err), 0)
      << err;
  const io::Manifest m = io::readVerifiedManifest(dir + "/x.manifest.json");
  const json& e = m.extra.at("steadiness").at("extrapolated");
  ASSERT_TRUE(e.is_object()) << m.extra.at("steadiness").dump();
  const double t_jump = e.at("time").get<double>(), f = e.at("flow_scale").get<double>();
  EXPECT_NEAR(t_jump, 1.0, 0.011);
  EXPECT_GT(std::fabs(f - 1.0), 0.01);
  // the kinetic energy steps by about f^2 between the records around it
  io::H5Reader file(dir + "/x.h5");
  const std::vector<double> t = file.readDoubles("flow/time"), ke = file.readDoubles("flow/kinetic_energy");
  std::size_t k = 0;
  while (k + 1 < t.size() && t[k] < t_jump - 1e-9) ++k;
  ASSERT_GT(k, 0u);
  ASSERT_LT(k + 1, t.size());
  EXPECT_NEAR(ke[k + 1] / ke[k], f * f, 0.15 * f * f);
  // judged afresh from there: no window before the jump
  EXPECT_GE(m.extra.at("steadiness").at("window")[0].get<double>(), t_jump - 1e-9);
}
