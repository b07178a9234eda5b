// The fit stage end to end: two synthetic bin cases (rheology.h5 + manifest) built from
// known laws, fitted with data/fit.json; the Jop parameters must come back.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "io/atomic_file.hpp"
#include "io/h5_file.hpp"
#include "io/manifest.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Truth {
  double mu_s = 0.36, mu_m = 0.62, i0 = 0.08;  // Jop
  double a = 3.0, b = 0.9;                     // 1/eta_bar = a I^b
  double g = 1.2, h = 0.5;                     // u_bar^2 = g I^h
  double m = 2.0, n = 1.9;                     // 1/eta_hat = m I^n
  double phi_m = 0.64, r = 0.077, s = 0.163;   // phi = phi_m - r I^s
  double ky_0 = 1.01, ky_inf = 1.05, ky_i = 0.03;  // P_y'/P = k_0 + (k_inf - k_0)/(1 + I_k/I)
};

constexpr std::size_t kNy = 10, kNx = 8;

// One synthetic rheology.h5: rows 1..8 are the ROI; I rises along the grid from 0.005
// to 0.15; every quantity has 0.2 % relative noise and that as its standard error.
// For the incline, control is the angle and v_x(y) = 0.01 (H^1.5 - (H - y)^1.5), the
// appendix's shape, whose prefactor some n in (1, 2) reproduces.
std::string writeCase(const fs::path& dir, const std::string& system, double control,
                      std::uint64_t seed, bool steady = true) {
  const Truth t;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double noise = 0.002;
  std::map<std::string, std::vector<double>> mean, se;
  std::mt19937_64 ratio_rng(seed + 1000);  // the stress ratios' own stream: the others' draws stay as they were
  auto put = [&](const std::string& q, double exact, std::mt19937_64* source = nullptr) {
    mean[q].push_back(exact * (1.0 + noise * unit(source ? *source : rng)));
    se[q].push_back(noise * std::fabs(exact));
  };
  std::vector<std::int64_t> roi;
  for (std::size_t j = 0; j < kNy; ++j) {
    for (std::size_t i = 0; i < kNx; ++i) {
      const double inertial = 0.005 + 0.145 * (j * kNx + i) / (kNy * kNx - 1.0);
      mean["I"].push_back(inertial);
      se["I"].push_back(1e-4 * inertial);
      put("mu", t.mu_s + (t.mu_m - t.mu_s) / (1.0 + t.i0 / inertial));
      put("eta_bar", 1.0 / (t.a * std::pow(inertial, t.b)));
      put("u_bar2", t.g * std::pow(inertial, t.h));
      put("eta_hat", 1.0 / (t.m * std::pow(inertial, t.n)));
      put("phi", t.phi_m - t.r * std::pow(inertial, t.s));
      put("P_y_by_P", t.ky_0 + (t.ky_inf - t.ky_0) / (1.0 + t.ky_i / inertial), &ratio_rng);
      put("P_z_by_P", 0.95, &ratio_rng);
      put("speed", 0.5);
      put("eta", 2.0);
      const double depth = 36.0 - (0.5 + j);  // H - y, free surface 36, base 0
      put("v_x", 0.01 * (std::pow(36.0, 1.5) - std::pow(depth, 1.5)));
      roi.push_back(j >= 1 && j <= 8 ? 1 : 0);
    }
  }
  const std::string stem = system + "_" + std::to_string(static_cast<int>(control));
  const fs::path h5 = dir / (stem + ".h5");
  {
    io::H5Writer out(h5.string());
    out.writeString("system", system);
    const char* key = system == "bin" ? "outlet_width" : "angle_deg";
    out.writeString("config", json{{system, {{key, control}}}}.dump());
    out.writeScalar("free_surface", 36.0);
    out.writeScalar("base_height", 0.0);
    out.writeScalar("num_runs", 2.0);
    std::vector<double> x, y;
    for (std::size_t i = 0; i < kNx; ++i) x.push_back(-15.0 + 0.5 + i);
    for (std::size_t j = 0; j < kNy; ++j) y.push_back(0.5 + j);
    out.writeDoubles("grid/x", x, {kNx});
    out.writeDoubles("grid/y", y, {kNy});
    out.writeInts("roi", roi, {kNy, kNx});
    for (const auto& [q, values] : mean) {
      out.writeDoubles("mean/" + q, values, {kNy, kNx});
      out.writeDoubles("stderr/" + q, se[q], {kNy, kNx});
    }
  }
  io::Manifest manifest;
  manifest.stage = "transform";
  manifest.extra["steady"] = steady;
  manifest.outputs.push_back(io::recordFile(h5.string()));
  const fs::path manifest_path = dir / (stem + ".manifest.json");
  io::writeManifest(manifest_path.string(), manifest);
  return manifest_path.string();
}

const std::string kDefaultSettings = std::string(GR_SOURCE_DIR) + "/data/default/fit.json";

// Runs the stage with `settings`; its stderr goes to `stderr_file` when one is given.
int runFitWith(const std::string& settings, const std::string& arguments,
               const std::string& stderr_file = "/dev/null") {
  const std::string command = std::string(GR_BINARY_DIR) + "/bin/fit --settings " + settings +
                              " " + arguments + " > /dev/null 2> " + stderr_file;
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int runFit(const std::string& arguments) { return runFitWith(kDefaultSettings, arguments); }

// The stage's exit status and stderr, with the default settings. Every error exits 1, so
// the message is what tells them apart.
struct Outcome {
  int status = -1;
  std::string err;
};
Outcome runFitCapturing(const fs::path& dir, const std::string& arguments) {
  const fs::path log = dir / "stderr.txt";
  const int status = runFitWith(kDefaultSettings, arguments, log.string());
  return {status, io::readText(log.string())};
}

// data/default/fit.json with one change applied, written into dir.
std::string settingsWith(const fs::path& dir, const std::string& name,
                         const std::function<void(json&)>& change) {
  json settings = json::parse(io::readText(kDefaultSettings));
  change(settings);
  const fs::path path = dir / name;
  io::writeTextAtomically(path.string(), settings.dump(2));
  return path.string();
}

class FitStage : public ::testing::Test {
 protected:
  void SetUp() override {
    // one folder per test: ctest -j runs the tests of this suite at the same time
    dir_ = fs::path(GR_BINARY_DIR) / "tests" / "fit_stage_work" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    manifests_ = writeCase(dir_, "bin", 6.0, 31) + " " + writeCase(dir_, "bin", 8.0, 32);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string manifests_;
};

TEST_F(FitStage, RecoversJopParametersFromTwoCases) {
  ASSERT_TRUE(fs::exists(std::string(GR_BINARY_DIR) + "/bin/fit")) << "build the fit target first";
  const fs::path out = dir_ / "bin_fits.json";
  ASSERT_EQ(runFit("--family bin " + manifests_ + " --out " + out.string()), 0);

  const json fits = json::parse(io::readText(out.string()));
  const json& jop = fits.at("fits").at("jop");
  const Truth t;
  const double truth[] = {t.mu_s, t.mu_m, t.i0};
  const char* names[] = {"mu_s", "mu_m", "I0"};
  for (int k = 0; k < 3; ++k) {
    const json& p = jop.at("params").at(names[k]);
    EXPECT_NEAR(p.at("value").get<double>(), truth[k], 3.0 * p.at("se").get<double>()) << names[k];
  }
  // the normal-stress ratio the continuum needs, by the same form
  const json& ratio = fits.at("fits").at("normal_stress_y");
  const double ratio_truth[] = {t.ky_0, t.ky_inf, t.ky_i};
  const char* ratio_names[] = {"k_0", "k_inf", "I_k"};
  for (int k = 0; k < 3; ++k) {
    const json& p = ratio.at("params").at(ratio_names[k]);
    EXPECT_NEAR(p.at("value").get<double>(), ratio_truth[k], 3.0 * p.at("se").get<double>()) << ratio_names[k];
  }
  // determined by the data, the form is kept; its constant limit is written beside it, unused
  EXPECT_TRUE(ratio.at("replaced_by").is_null());
  EXPECT_EQ(fits.at("fits").at("normal_stress_y_constant").at("choice").get<std::string>().rfind("not used", 0), 0u);
  // ROI: 2 cases x 8 rows x 8 columns = 128 points; I > 0.02 drops those with
  // I = 0.005 + 0.145 k/79 <= 0.02, i.e. k <= 8, of which k = 8 lies in the ROI (row 1).
  EXPECT_EQ(jop.at("n_input").get<int>(), 128);
  EXPECT_EQ(jop.at("n_excluded").at("below_range").get<int>(), 2);  // k = 8 in each case
  EXPECT_EQ(jop.at("n_used").get<int>(), 126);
  EXPECT_EQ(jop.at("dof").get<int>(), 123);  // 126 - 3
  // how well it fits: synthetic data of the right law with right errors
  EXPECT_EQ(jop.at("goodness").at("verdict"), "good") << jop.at("goodness").dump();
  EXPECT_EQ(jop.at("goodness").at("by_case").size(), 2u);
  // two cases: no case jackknife, so the reported se is the within-fit one
  EXPECT_TRUE(jop.at("params").at("mu_s").at("se_case_jackknife").is_null());
  EXPECT_EQ(jop.at("params").at("mu_s").at("se"), jop.at("params").at("mu_s").at("se_within"));
  EXPECT_TRUE(fs::exists(dir_ / "bin_fits_jop_residuals.dat"));
  EXPECT_TRUE(fits.at("fits").contains("phi_low_I"));
  EXPECT_TRUE(fs::exists(dir_ / "bin_fits_jop_points.dat"));
  EXPECT_TRUE(fs::exists(dir_ / "bin_fits_jop_curve.dat"));
  // The manifest lists every output with a hash that verifies.
  const io::Manifest manifest = io::readVerifiedManifest((dir_ / "bin_fits.manifest.json").string());
  EXPECT_EQ(manifest.stage, "fit");
  EXPECT_GE(manifest.outputs.size(), 13u);  // json + 6 fits x 2 files
}

TEST_F(FitStage, RefusesATamperedInput) {
  std::ofstream(dir_ / "bin_6.h5", std::ios::app) << "x";  // hash no longer matches
  const Outcome run = runFitCapturing(dir_, "--family bin " + manifests_ + " --out " + (dir_ / "f.json").string());
  EXPECT_EQ(run.status, 1);
  EXPECT_FALSE(fs::exists(dir_ / "f.json"));
  // names the file whose hash no longer matches its manifest, and not the untouched one
  EXPECT_NE(run.err.find("error: manifest "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("bin_6.h5 has sha256 "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("but the manifest records"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("bin_8.h5"), std::string::npos) << run.err;
}

TEST_F(FitStage, InclineFamilyFitsProfilesOfTheAnglesGiven) {
  const std::string incline = writeCase(dir_, "incline", 20.5, 33) + " " +
                              writeCase(dir_, "incline", 22.5, 34);
  const fs::path out = dir_ / "incline_fits.json";
  ASSERT_EQ(runFit("--family incline " + incline + " --out " + out.string()), 0);
  const json fits = json::parse(io::readText(out.string())).at("fits");
  ASSERT_TRUE(fits.contains("profile_joint"));
  ASSERT_TRUE(fits.contains("profile_theta_22.5"));
  EXPECT_FALSE(fits.contains("profile_theta_19.5"));
  // data/default/fit.json asks for 19.5, 20.5, 21.5, 22.5: two have no case.
  EXPECT_EQ(fits.at("profile_joint").at("cases_missing"), (json{"19.5", "21.5"}));
  EXPECT_EQ(fits.at("profile_joint").at("n_input").get<int>(), 20);  // 2 cases x 10 rows
  // m is the one of this family's eta_hat fit.
  EXPECT_EQ(fits.at("profile_joint").at("fixed_params").at("m"),
            fits.at("eta_hat").at("params").at("m").at("value"));
  const double n = fits.at("profile_joint").at("params").at("n").at("value").get<double>();
  EXPECT_GT(n, 1.0);
  EXPECT_LT(n, 2.0);
}

TEST_F(FitStage, AParameterOnItsBoundIsHeldAndMarkedInTheJson) {
  // The synthetic bin data have I0 = Truth().i0; capping I0 below it puts the fit on the cap.
  const Truth t;
  const std::string settings = settingsWith(dir_, "capped_jop.json", [&t](json& s) {
    s["bin"]["jop"]["bounds"]["I0"] = {1e-6, 0.5 * t.i0};
    s["bin"]["jop"]["initial_guess"]["I0"] = 0.25 * t.i0;  // inside the bounds
  });
  const fs::path out = dir_ / "bin_fits.json";
  ASSERT_EQ(runFitWith(settings, "--family bin " + manifests_ + " --out " + out.string()), 0);
  const json fits = json::parse(io::readText(out.string()));
  const json& jop = fits.at("fits").at("jop");
  EXPECT_EQ(jop.at("status"), "ok_at_bound");
  const json& i0 = jop.at("params").at("I0");
  EXPECT_EQ(i0.at("at_bound"), "upper");
  EXPECT_DOUBLE_EQ(i0.at("value").get<double>(), 0.5 * t.i0);
  EXPECT_TRUE(i0.at("se").is_null());
  EXPECT_TRUE(jop.at("params").at("mu_s").at("at_bound").is_null());
  EXPECT_GT(jop.at("params").at("mu_s").at("se").get<double>(), 0.0);  // conditional on I0
  EXPECT_EQ(jop.at("dof").get<int>(), 124);  // 126 points - 2 free parameters
  EXPECT_NE(jop.at("reason").get<std::string>().find("I0 at its upper bound"), std::string::npos);
}

TEST_F(FitStage, AFilterLeavingNoPointsFailsThatFitAndTheStageGoesOn) {
  // The synthetic I runs from 0.005 to 0.15: I > 0.5 leaves no jop point.
  const std::string settings = settingsWith(dir_, "no_jop.json", [](json& s) {
    s["bin"]["jop"]["I_greater_than"] = 0.5;
  });
  const fs::path out = dir_ / "bin_fits.json";
  const fs::path log = dir_ / "stderr.txt";
  ASSERT_EQ(runFitWith(settings, "--family bin " + manifests_ + " --out " + out.string(),
                       log.string()), 0);
  const json result = json::parse(io::readText(out.string()));
  const json& jop = result.at("fits").at("jop");
  EXPECT_EQ(jop.at("status"), "failed");
  const std::string reason = jop.at("reason").get<std::string>();
  EXPECT_NE(reason.find("left 0 points"), std::string::npos) << reason;
  EXPECT_NE(reason.find("at least 4 needed"), std::string::npos) << reason;  // 3 parameters + 1
  EXPECT_TRUE(jop.at("params").is_null());
  EXPECT_EQ(jop.at("n_input").get<int>(), 128);  // 2 cases x 8 x 8 ROI points
  EXPECT_EQ(jop.at("n_used").get<int>(), 0);
  EXPECT_EQ(jop.at("n_excluded").at("below_range").get<int>(), 128);
  EXPECT_EQ(jop.at("range").at("x_greater_than").get<double>(), 0.5);
  // The others still fit.
  for (const char* name : {"eta_bar", "u_bar", "eta_hat", "phi_low_I", "phi_high_I", "phi_to_outlet"}) {
    EXPECT_EQ(result.at("fits").at(name).at("status"), "ok") << name;
  }
  EXPECT_EQ(result.at("fit_status").at("failed"), (json{"jop"}));
  // The failed fit's files exist: points = header only (no point kept), curve = header only.
  EXPECT_EQ(io::readText((dir_ / "bin_fits_jop_points.dat").string()), "# I mu se case\n");
  const std::string curve = io::readText((dir_ / "bin_fits_jop_curve.dat").string());
  EXPECT_EQ(curve.rfind("#", 0), 0u);
  EXPECT_EQ(std::count(curve.begin(), curve.end(), '\n'), 1);  // the comment line only
  EXPECT_NE(io::readText(log.string()).find("warning: fit 'jop' failed: "), std::string::npos);
  // --strict: the same outputs, exit status 1, and the count of failed fits is the reason.
  EXPECT_EQ(runFitWith(settings, "--strict --family bin " + manifests_ + " --out " + out.string(),
                       log.string()),
            1);
  EXPECT_TRUE(fs::exists(out));
  const std::string strict_err = io::readText(log.string());
  EXPECT_NE(strict_err.find("error: 1 of 11 fits failed (--strict)"), std::string::npos) << strict_err;
}

TEST_F(FitStage, StrictPassesWhenEveryFitSucceeds) {
  EXPECT_EQ(runFit("--strict --family bin " + manifests_ + " --out " + (dir_ / "f.json").string()),
            0);
}

TEST_F(FitStage, InclineProfileIsUndeterminedWhenEtaHatFails) {
  const std::string incline = writeCase(dir_, "incline", 20.5, 33) + " " +
                              writeCase(dir_, "incline", 22.5, 34);
  const std::string settings = settingsWith(dir_, "no_eta_hat.json", [](json& s) {
    s["incline"]["eta_hat"]["I_greater_than"] = 0.5;  // no I above 0.15 in the cases
  });
  const fs::path out = dir_ / "incline_fits.json";
  ASSERT_EQ(runFitWith(settings, "--family incline " + incline + " --out " + out.string()), 0);
  const json fits = json::parse(io::readText(out.string())).at("fits");
  EXPECT_EQ(fits.at("eta_hat").at("status"), "failed");
  const json& joint = fits.at("profile_joint");
  EXPECT_EQ(joint.at("status"), "failed");  // no m substituted
  EXPECT_EQ(joint.at("reason").get<std::string>().rfind("undetermined:", 0), 0u) << joint.dump();
}

TEST_F(FitStage, AnUnsteadyCaseIsLeftOutUnlessIncluded) {
  const std::string steady = writeCase(dir_, "bin", 7.0, 35);
  const std::string unsteady = writeCase(dir_, "bin", 9.0, 36, /*steady=*/false);
  const fs::path out = dir_ / "f.json";
  ASSERT_EQ(runFit("--family bin " + steady + " " + unsteady + " --out " + out.string()), 0);
  json fits = json::parse(io::readText(out.string()));
  EXPECT_EQ(fits.at("excluded_unsteady"), json::array({unsteady}));
  EXPECT_EQ(fits.at("inputs").size(), 1u);
  ASSERT_EQ(runFit("--include-unsteady --family bin " + steady + " " + unsteady + " --out " + out.string()), 0);
  fits = json::parse(io::readText(out.string()));
  EXPECT_TRUE(fits.at("excluded_unsteady").empty());
  EXPECT_EQ(fits.at("inputs").size(), 2u);
}

TEST_F(FitStage, RejectsAnUnknownFamily) {
  const Outcome run = runFitCapturing(dir_, "--family hopper " + manifests_ + " --out " + (dir_ / "f.json").string());
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("error: family 'hopper' is not one of: bin, incline"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir_ / "f.json"));
}

}  // namespace
