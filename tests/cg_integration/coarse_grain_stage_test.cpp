// The coarse-grain stage end to end: two tiny run.h5 files and their manifests
// are written with src/io, the stage executable merges them, and the output's
// shapes, values and manifest are checked; edited inputs are refused.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cg/moments.hpp"
#include "io/h5_file.hpp"
#include "io/manifest.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kStage = std::string(GR_BINARY_DIR) + "/bin/coarse-grain";

// Grid: x centres -1, 0, 1 (periodic), y centres 0.5, 1.5, z centres 0.5, 1.5 (periodic).
cg::BoxGrid tinyGrid() {
  return cg::BoxGrid({-1.5, 3, 1.0, 1.0, true}, {0.0, 2, 1.0, 1.0, false},
                     {0.0, 2, 1.0, 1.0, true});
}

// One run: `samples` samples of one particle (R = 1/2) at rest in every box, mass rate `rate`.
void writeRun(const fs::path& dir, const std::string& stem, int seed, int samples, double rate,
              const json& config, bool steady = true, double drift_rate = 0.0, json branched = nullptr) {
  const cg::BoxGrid grid = tinyGrid();
  cg::MomentAccumulator acc(grid);
  std::vector<double> x, y, z, zero, radius, mass;
  for (std::size_t iz = 0; iz < 2; ++iz)
    for (std::size_t iy = 0; iy < 2; ++iy)
      for (std::size_t ix = 0; ix < 3; ++ix) {
        x.push_back(grid.x().centre(ix));
        y.push_back(grid.y().centre(iy));
        z.push_back(grid.z().centre(iz));
        zero.push_back(0.0);
        radius.push_back(0.5);
        mass.push_back(1.0);
      }
  for (int s = 0; s < samples; ++s) {
    acc.addParticles(x.size(), x.data(), y.data(), z.data(), zero.data(), zero.data(),
                     zero.data(), radius.data(), mass.data());
    acc.endSample();
  }
  const std::string h5 = (dir / (stem + ".h5")).string();
  {
    io::H5Writer w(h5);
    w.writeString("system", "bin");
    w.writeString("config", config.dump());
    w.writeString("cg_moment_names", json(cg::momentNames()).dump());
    w.writeDoubles("cg/grid/x", {-1.0, 0.0, 1.0}, {3});
    w.writeDoubles("cg/grid/y", {0.5, 1.5}, {2});
    w.writeDoubles("cg/grid/z", {0.5, 1.5}, {2});
    w.writeScalar("cg/width", 1.0);
    w.writeScalar("cg/samples", samples);
    w.writeScalar("cg/sample_volume", 1.0);
    w.writeDoubles("cg/moments", acc.sums(), {2, 2, 3, cg::moment::kPerBox});
    w.writeDoubles("profile/y_edges", {0.0, 1.0, 2.0}, {3});
    w.writeDoubles("profile/counts", {6.0 * samples, 6.0 * samples}, {2});
    w.writeDoubles("flow/time", {0.0, 1.0, 2.0}, {3});
    w.writeDoubles("flow/discharged_mass", {0.0, rate, 2.0 * rate}, {3});
    w.writeDoubles("flow/kinetic_energy", {0.0, 0.0, 0.0}, {3});
    w.writeDoubles("flow/free_surface", {9.0, 2.0, 4.0}, {3});
    w.writeDoubles("flow/contacts", {0.0, 0.0, 0.0}, {3});
    w.writeDoubles("flow/mean_speed", {1.0, 1.0, 1.0}, {3});
    w.writeScalar("flow/mass_rate", rate);
    w.writeScalar("flow/window_start", 1.0);
    w.writeScalar("flow/window_end", 2.0);
  }
  io::Manifest m;
  m.stage = "simulate";
  m.config = config;
  m.config["seed"] = seed;
  m.seed = seed;
  // simulate's verdict: a member from rest, or branched ({own_window_steady, spin_up_steady})
  m.extra["steadiness"] = {{"steady", steady}, {"series", {{"kinetic_energy", {{"drift_rate", drift_rate}}}}}};
  if (branched.is_object()) m.extra["steadiness"].update(branched);
  m.outputs.push_back(io::recordFile(h5));
  io::writeManifest((dir / (stem + ".manifest.json")).string(), m);
}

int runStage(const std::string& args, const fs::path& log) {
  return std::system((kStage + " " + args + " > " + log.string() + " 2>&1").c_str());
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

class CoarseGrainStage : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(kStage)) << "build the coarse-grain target first: " << kStage;
    dir_ = fs::path(GR_BINARY_DIR) / "tests" / "cg_integration_work" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    config_ = {{"system", "bin"}, {"bin", {{"outlet_width", 8.0}}}};
    writeRun(dir_, "run1", 1, 2, 40.0, config_);
    writeRun(dir_, "run2", 2, 3, 50.0, config_);
  }
  std::string manifest(const std::string& stem) const {
    return (dir_ / (stem + ".manifest.json")).string();
  }
  fs::path dir_;
  json config_;
};

}  // namespace

TEST_F(CoarseGrainStage, MergesTwoRunsIntoFieldsWithTheAgreedShapes) {
  const std::string out = (dir_ / "fields.h5").string();
  ASSERT_EQ(runStage(manifest("run1") + " " + manifest("run2") + " --out " + out, dir_ / "log"), 0)
      << readAll(dir_ / "log");
  io::H5Reader r(out);
  EXPECT_DOUBLE_EQ(r.readScalar("num_runs"), 2.0);
  EXPECT_DOUBLE_EQ(r.readScalar("base_height"), 0.0);  // bin: the base is y = 0
  EXPECT_EQ(r.readString("system"), "bin");
  EXPECT_EQ(json::parse(r.readString("config")), config_);  // the run config minus the seed
  io::Shape shape;
  EXPECT_EQ(r.readDoubles("grid/x", &shape), (std::vector<double>{-1.0, 0.0, 1.0}));
  const std::vector<double> n = r.readDoubles("mean/number_density", &shape);
  EXPECT_EQ(shape, (io::Shape{2, 3}));  // [n_y, n_x]
  for (double v : n) EXPECT_DOUBLE_EQ(v, 1.0);  // 2 particles per sample / (2 boxes of V_b = 1)
  r.readDoubles("stderr/phi", &shape);
  EXPECT_EQ(shape, (io::Shape{2, 3}));
  r.readDoubles("jackknife/stress", &shape);
  EXPECT_EQ(shape, (io::Shape{2, 2, 3, 3, 3}));  // [R, n_y, n_x, 3, 3]
  r.readDoubles("mean/velocity", &shape);
  EXPECT_EQ(shape, (io::Shape{2, 3, 3}));
  r.readDoubles("fields3d/velocity", &shape);
  EXPECT_EQ(shape, (io::Shape{2, 2, 3, 3}));  // [n_z, n_y, n_x, 3]
  r.readDoubles("fields3d/phi", &shape);
  EXPECT_EQ(shape, (io::Shape{2, 2, 3}));
  EXPECT_DOUBLE_EQ(r.readScalar("flow/mass_rate_mean"), 45.0);    // (40 + 50) / 2
  EXPECT_DOUBLE_EQ(r.readScalar("flow/mass_rate_stderr"), 5.0);   // |40 - 50| / 2
  EXPECT_DOUBLE_EQ(r.readScalar("flow/free_surface_mean"), 3.0);  // samples t in [1, 2]: (2 + 4)/2
  // n(y) = 6 S / (S x 1 x 3 x 2): 1 per unit volume in each bin, the same in both runs.
  EXPECT_EQ(r.readDoubles("profile/number_density_mean"), (std::vector<double>{1.0, 1.0}));
  const io::Manifest m = io::readVerifiedManifest((dir_ / "fields.manifest.json").string());
  EXPECT_EQ(m.stage, "coarse-grain");
  EXPECT_EQ(m.inputs.size(), 4u);  // two run files and two manifests
}

TEST_F(CoarseGrainStage, RefusesARunWhoseHashNoLongerMatches) {
  {
    std::ofstream edit(dir_ / "run2.h5", std::ios::app | std::ios::binary);
    edit << "x";  // the file no longer has the recorded sha256
  }
  const std::string out = (dir_ / "fields.h5").string();
  EXPECT_NE(runStage(manifest("run1") + " " + manifest("run2") + " --out " + out, dir_ / "log"), 0);
  EXPECT_NE(readAll(dir_ / "log").find("sha256"), std::string::npos) << readAll(dir_ / "log");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CoarseGrainStage, RefusesOneRunAndRunsOfAnotherConfig) {
  const std::string out = (dir_ / "fields.h5").string();
  EXPECT_NE(runStage(manifest("run1") + " --out " + out, dir_ / "log"), 0);
  EXPECT_NE(readAll(dir_ / "log").find("need >= 2"), std::string::npos) << readAll(dir_ / "log");
  json other = config_;
  other["bin"]["outlet_width"] = 6.0;
  writeRun(dir_, "run3", 3, 2, 30.0, other);
  EXPECT_NE(runStage(manifest("run1") + " " + manifest("run3") + " --out " + out, dir_ / "log"), 0);
  EXPECT_NE(readAll(dir_ / "log").find("another config"), std::string::npos)
      << readAll(dir_ / "log");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CoarseGrainStage, RefusesAnUnsteadyMemberUnlessToldToKeepItAndThenLabelsTheCase) {
  writeRun(dir_, "run3", 3, 2, 30.0, config_, /*steady=*/false);
  const std::string out = (dir_ / "fields.h5").string();
  EXPECT_NE(runStage(manifest("run1") + " " + manifest("run3") + " --out " + out, dir_ / "log"), 0);
  EXPECT_NE(readAll(dir_ / "log").find("is not steady"), std::string::npos) << readAll(dir_ / "log");
  EXPECT_FALSE(fs::exists(out));
  ASSERT_EQ(runStage(manifest("run1") + " " + manifest("run3") + " --keep-unsteady --out " + out, dir_ / "log"), 0)
      << readAll(dir_ / "log");
  io::H5Reader r(out);
  EXPECT_EQ(r.readScalar("steady"), 0.0);
  EXPECT_EQ(r.readDoubles("flow/steady_runs"), (std::vector<double>{1.0, 0.0}));
  const io::Manifest m = io::readVerifiedManifest((dir_ / "fields.manifest.json").string());
  EXPECT_FALSE(m.extra.at("steady").get<bool>());
  EXPECT_EQ(m.extra.at("unsteady_members"), json::array({manifest("run3")}));
  // two steady members: the case is steady
  ASSERT_EQ(runStage(manifest("run1") + " " + manifest("run2") + " --out " + out, dir_ / "log"), 0);
  EXPECT_TRUE(io::readVerifiedManifest((dir_ / "fields.manifest.json").string()).extra.at("steady").get<bool>());
}

TEST_F(CoarseGrainStage, ABranchedMemberIsAdmittedByItsSpinUpAndTheCaseJudgedByTheMembersDrifts) {
  const std::string out = (dir_ / "fields.h5").string();
  // own windows flagged, spin-ups steady, drifts 1e-3 and -1e-3: mean 0, the case steady
  writeRun(dir_, "b1", 4, 2, 30.0, config_, false, 1e-3, {{"own_window_steady", false}, {"spin_up_steady", true}});
  writeRun(dir_, "b2", 5, 2, 30.0, config_, false, -1e-3, {{"own_window_steady", false}, {"spin_up_steady", true}});
  ASSERT_EQ(runStage(manifest("b1") + " " + manifest("b2") + " --out " + out, dir_ / "log"), 0) << readAll(dir_ / "log");
  {
    io::H5Reader r(out);
    EXPECT_EQ(r.readScalar("steady"), 1.0);
    EXPECT_EQ(r.readDoubles("flow/steady_runs"), (std::vector<double>{1.0, 1.0}));
    EXPECT_EQ(r.readDoubles("flow/own_window_steady_runs"), (std::vector<double>{0.0, 0.0}));
    const json e = json::parse(r.readString("flow/ensemble_steadiness"));
    EXPECT_NEAR(e.at("series").at("kinetic_energy").at("mean_drift_rate").get<double>(), 0.0, 1e-15);
    EXPECT_NEAR(e.at("series").at("kinetic_energy").at("mean_drift_rate_se").get<double>(), 1e-3, 1e-15);
  }
  // a common drift of 1e-2 +- 1e-4 per time unit is beyond 2e-4 + 3 se: refused, or kept and labelled
  writeRun(dir_, "d1", 6, 2, 30.0, config_, true, 1.01e-2, {{"own_window_steady", true}, {"spin_up_steady", true}});
  writeRun(dir_, "d2", 7, 2, 30.0, config_, true, 0.99e-2, {{"own_window_steady", true}, {"spin_up_steady", true}});
  EXPECT_NE(runStage(manifest("d1") + " " + manifest("d2") + " --out " + out, dir_ / "log"), 0);
  EXPECT_NE(readAll(dir_ / "log").find("drifts together are not steady"), std::string::npos) << readAll(dir_ / "log");
  ASSERT_EQ(runStage(manifest("d1") + " " + manifest("d2") + " --keep-unsteady --out " + out, dir_ / "log"), 0);
  const io::Manifest m = io::readVerifiedManifest((dir_ / "fields.manifest.json").string());
  EXPECT_FALSE(m.extra.at("steady").get<bool>());
  EXPECT_TRUE(m.extra.at("unsteady_members").empty());
  EXPECT_FALSE(m.extra.at("ensemble_steadiness").at("steady").get<bool>());
  // a branched member whose spin-up was not steady is refused
  writeRun(dir_, "s1", 8, 2, 30.0, config_, false, 0.0, {{"own_window_steady", true}, {"spin_up_steady", false}});
  EXPECT_NE(runStage(manifest("b1") + " " + manifest("s1") + " --out " + out, dir_ / "log"), 0);
  EXPECT_NE(readAll(dir_ / "log").find("is not steady"), std::string::npos) << readAll(dir_ / "log");
}
