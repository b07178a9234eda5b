// The transform stage end to end: a tiny fields.h5 of simple shear plus its manifest
// in, rheology.h5 / rheology.dat / manifest out (needs the `transform` executable,
// built by the default target).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/h5_file.hpp"
#include "io/manifest.hpp"

namespace {

namespace fs = std::filesystem;

// Simple shear v_x = gdot y on y_j = j + 0.5 (j < 30), x_i = i + 0.5 (i < 4), with a
// Newtonian stress sigma = P I - 2 eta D (D_xy = gdot/2). Run replica r has viscosity
// eta (1 + 0.01 (r - 1)); phi is 0.6 up to y = 20 and 0 above, so the free surface lies
// halfway between the box centres 19.5 and 20.5.
constexpr std::size_t kNy = 30, kNx = 4, kRuns = 3;
constexpr double kShearRate = 0.2, kPressure = 8.0, kViscosity = 3.0;

void writeField(io::H5Writer& out, const std::string& name, std::vector<double> (*point)(double y, double eta),
                io::Shape per_point) {
  std::vector<double> mean, replicas;
  for (std::size_t r = 0; r <= kRuns; ++r) {
    const double eta = r == kRuns ? kViscosity : kViscosity * (1.0 + 0.01 * (static_cast<double>(r) - 1.0));
    std::vector<double>& target = r == kRuns ? mean : replicas;
    for (std::size_t j = 0; j < kNy; ++j) {
      for (std::size_t i = 0; i < kNx; ++i) {
        const std::vector<double> v = point(j + 0.5, eta);
        target.insert(target.end(), v.begin(), v.end());
      }
    }
  }
  io::Shape shape = {kNy, kNx};
  shape.insert(shape.end(), per_point.begin(), per_point.end());
  out.writeDoubles("mean/" + name, mean, shape);
  shape.insert(shape.begin(), kRuns);
  out.writeDoubles("jackknife/" + name, replicas, shape);
}

// dense_to_top: phi stays 0.6 on the whole grid (the surface lies above it); the file
// then carries the runs' flow/free_surface_mean = 25 for the stage to fall back on.
std::string writeFieldsCase(const fs::path& dir, bool dense_to_top = false) {
  const std::string fields = (dir / "fields.h5").string();
  {
    io::H5Writer out(fields);
    out.writeString("system", "bin");
    out.writeString("config", R"({"system":"bin","outlet_width":8})");
    out.writeScalar("base_height", 0.0);
    out.writeScalar("num_runs", static_cast<double>(kRuns));
    std::vector<double> x, y;
    for (std::size_t i = 0; i < kNx; ++i) x.push_back(i + 0.5);
    for (std::size_t j = 0; j < kNy; ++j) y.push_back(j + 0.5);
    out.writeDoubles("grid/x", x, {kNx});
    out.writeDoubles("grid/y", y, {kNy});
    writeField(out, "velocity", [](double y, double) { return std::vector<double>{kShearRate * y, 0.0, 0.0}; }, {3});
    writeField(out, "grad_v", [](double, double) {
      return std::vector<double>{0.0, kShearRate, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}; }, {3, 3});
    if (dense_to_top) {
      writeField(out, "phi", [](double, double) { return std::vector<double>{0.6}; }, {});
      out.writeScalar("flow/free_surface_mean", 25.0);
    } else {
      writeField(out, "phi", [](double y, double) { return std::vector<double>{y < 20.0 ? 0.6 : 0.0}; }, {});
    }
    writeField(out, "stress", [](double, double eta) {
      const double s = -eta * kShearRate;  // -2 eta D_xy
      return std::vector<double>{kPressure, s, 0.0, s, kPressure, 0.0, 0.0, 0.0, kPressure}; }, {3, 3});
    writeField(out, "fluctuation", [](double, double) {
      return std::vector<double>{0.02, 0.0, 0.0, 0.0, 0.02, 0.0, 0.0, 0.0, 0.01}; }, {3, 3});
    out.close();
  }
  io::Manifest manifest;
  manifest.stage = "coarse-grain";
  manifest.config = {{"system", "bin"}, {"outlet_width", 8}};
  manifest.outputs = {io::recordFile(fields)};
  manifest.extra["steady"] = true;
  const std::string manifest_path = (dir / "fields.manifest.json").string();
  io::writeManifest(manifest_path, manifest);
  return manifest_path;
}

int runTransform(const std::string& arguments, const fs::path& log) {
  const std::string command = std::string(GR_BINARY_DIR) + "/bin/transform " + arguments + " > " +
                              log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class TransformStage : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(std::string(GR_BINARY_DIR) + "/bin/transform"))
        << "build the transform target first (cmake --build ... --target transform)";
    dir_ = fs::path(::testing::TempDir()) / ("gr_transform_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(TransformStage, SimpleShearGivesMuEtaPsiWithJackknifeErrors) {
  const std::string manifest = writeFieldsCase(dir_);
  const std::string out = (dir_ / "rheology.h5").string();
  ASSERT_EQ(runTransform(manifest + " --out " + out, dir_ / "log.txt"), 0) << io::readText((dir_ / "log.txt").string());

  const io::H5Reader r(out);
  EXPECT_EQ(r.readString("system"), "bin");
  EXPECT_NEAR(r.readScalar("free_surface"), 20.0, 1e-12);  // phi 0.6 -> 0 between 19.5 and 20.5
  EXPECT_EQ(r.readScalar("num_runs"), 3.0);
  const std::vector<std::int64_t> roi = r.readInts("roi");
  // 0 + 5 < y < 20 - 9 keeps y = 5.5 .. 10.5: 6 rows of 4.
  std::int64_t inside = 0;
  for (auto v : roi) inside += v;
  EXPECT_EQ(inside, 6 * 4);
  EXPECT_EQ(roi[5 * kNx], 1);
  EXPECT_EQ(roi[11 * kNx], 0);

  const auto mu = r.readDoubles("mean/mu");
  const auto eta = r.readDoubles("mean/eta");
  const auto eta_se = r.readDoubles("stderr/eta");
  const auto psi = r.readDoubles("mean/psi");
  const auto gdot = r.readDoubles("mean/gdot");
  ASSERT_EQ(mu.size(), kNy * kNx);
  for (std::size_t p = 0; p < kNy * kNx; ++p) {
    EXPECT_NEAR(psi[p], 0.0, 1e-12);          // simple shear
    EXPECT_NEAR(gdot[p], kShearRate, 1e-12);
    EXPECT_NEAR(eta[p], kViscosity, 1e-12);   // tau_x'y' / (2 D_x'y') = eta gdot / gdot
    EXPECT_NEAR(mu[p], kViscosity * kShearRate / kPressure, 1e-12);  // |tau_xy| / P = 0.6/8
    // replicas eta (1 - 0.01), eta, eta (1 + 0.01): SE^2 = (2/3) 2 (0.01 eta)^2.
    EXPECT_NEAR(eta_se[p], kViscosity * 0.01 * std::sqrt(4.0 / 3.0), 1e-12);
  }

  const std::string table = io::readText((dir_ / "rheology.dat").string());
  EXPECT_EQ(table.rfind("# x y roi speed speed_se v_x v_x_se", 0), 0u);
  std::size_t rows = 0, blank = 0;
  std::ifstream lines(dir_ / "rheology.dat");
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) ++blank;
    else if (line[0] != '#') ++rows;
  }
  EXPECT_EQ(rows, kNy * kNx);  // one row per grid point
  EXPECT_EQ(blank, kNy);       // a blank line after each row of constant y
  const io::Manifest m = io::readVerifiedManifest((dir_ / "rheology.manifest.json").string());
  EXPECT_EQ(m.stage, "transform");
  EXPECT_EQ(m.outputs.size(), 2u);  // rheology.h5 and rheology.dat
  EXPECT_FALSE(fs::exists(out + ".tmp"));
}

TEST_F(TransformStage, CustomClearancesAndRefusedInputs) {
  const std::string manifest = writeFieldsCase(dir_);
  const std::string out = (dir_ / "rheology.h5").string();
  ASSERT_EQ(runTransform(manifest + " --out " + out + " --roi-base 2 --roi-surface 3", dir_ / "log.txt"), 0);
  std::int64_t inside = 0;
  for (auto v : io::H5Reader(out).readInts("roi")) inside += v;
  EXPECT_EQ(inside, 15 * 4);  // 2 < y < 17 keeps y = 2.5 .. 16.5

  EXPECT_EQ(runTransform(manifest + " --out " + out + " --roi-base -1", dir_ / "bad.txt"), 1);
  EXPECT_NE(io::readText((dir_ / "bad.txt").string()).find("error: --roi-base"), std::string::npos);

  std::ofstream((dir_ / "fields.h5"), std::ios::app) << "tampered";  // hash no longer matches
  EXPECT_EQ(runTransform(manifest + " --out " + out, dir_ / "hash.txt"), 1);
  EXPECT_NE(io::readText((dir_ / "hash.txt").string()).find("sha256"), std::string::npos);
}

TEST_F(TransformStage, GridEndingBelowTheSurfaceFallsBackToTheRunsFreeSurface) {
  const std::string manifest = writeFieldsCase(dir_, true);
  const std::string out = (dir_ / "rheology.h5").string();
  ASSERT_EQ(runTransform(manifest + " --out " + out, dir_ / "log.txt"), 0) << io::readText((dir_ / "log.txt").string());
  const io::H5Reader r(out);
  EXPECT_EQ(r.readScalar("free_surface"), 25.0);  // flow/free_surface_mean as written
  EXPECT_EQ(r.readString("free_surface_source"), "flow/free_surface_mean");
  EXPECT_NE(io::readText((dir_ / "log.txt").string()).find("warning:"), std::string::npos);
}

}  // namespace
