// The one io layer of the stages: numbers refused with the option's name, a manifest
// resolved to its verified output (a tampered one refused), stems and case names.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/atomic_file.hpp"
#include "io/manifest.hpp"
#include "io/number_text.hpp"
#include "io/stage_inputs.hpp"
#include "scratch_dir.hpp"

namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(NumberText, MalformedNumbersAreRefusedNamingTheOption) {
  EXPECT_DOUBLE_EQ(io::parseNumber("2.5e-3", "--step"), 2.5e-3);
  EXPECT_EQ(errorOf([] { io::parseNumber("1.5x", "--step"); }), "--step = \"1.5x\": must be a finite number");
  EXPECT_NE(errorOf([] { io::parseNumber("abc", "--lower"); }).find("--lower"), std::string::npos);
  EXPECT_NE(errorOf([] { io::parseNumber("inf", "--upper"); }), "");
  EXPECT_NE(errorOf([] { io::parseNumber("", "--upper"); }), "");
}

TEST(NumberText, MissingValuesReadAsNaNInDataAndNaInText) {
  EXPECT_EQ(io::formatNumber(std::nan("")), "NaN");
  EXPECT_EQ(io::formatNumber(1.0 / 3.0, 4), "0.3333");
  EXPECT_EQ(io::significant(std::nan(""), 3), "n/a");
  EXPECT_EQ(io::significant(47.0312, 4), "47.03");
  EXPECT_EQ(io::splitList("a,,b,c"), (std::vector<std::string>{"a", "b", "c"}));
  const auto j = nlohmann::json::parse(R"({"a": {"b": {"c": 2}}})");
  EXPECT_EQ(io::numberOrNaN(io::atPath(j, "a.b.c")), 2.0);
  EXPECT_TRUE(io::atPath(j, "a.x.c").is_null());
  EXPECT_TRUE(std::isnan(io::numberOrNaN(io::atPath(j, "a.b"))));
}

TEST(StageInputs, StemsAndCaseNames) {
  EXPECT_EQ(io::pathStem("out/x/fits.json"), "out/x/fits");
  EXPECT_EQ(io::caseName("build/d/rheology/bin_D8.manifest.json"), "bin_D8");
  EXPECT_EQ(io::caseName("incline_A19.5.h5"), "incline_A19.5");
}

TEST(StageInputs, AManifestResolvesToItsVerifiedOutput) {
  const std::string dir = scratch();
  const std::string data = dir + "/case.h5", fits = dir + "/case.json", manifest = dir + "/case.manifest.json";
  io::writeTextAtomically(data, "not really hdf5, only hashed");
  io::writeTextAtomically(fits, "{}");
  io::Manifest m;
  m.stage = "test";
  m.outputs = {io::recordFile(data), io::recordFile(fits)};
  io::writeManifest(manifest, m);
  EXPECT_EQ(io::resolveH5(manifest), data);
  EXPECT_EQ(io::resolveJson(manifest), fits);
  EXPECT_EQ(io::resolveH5(data), data);  // a data file is taken as it is
  EXPECT_NE(errorOf([&] { io::resolveH5(dir + "/missing.h5"); }).find("does not exist"), std::string::npos);
  io::writeTextAtomically(data, "changed after the manifest was written");
  EXPECT_NE(errorOf([&] { io::resolveH5(manifest); }).find("sha256"), std::string::npos);
  EXPECT_NE(errorOf([&] { io::readJsonFile(data); }).find("not valid JSON"), std::string::npos);
}

}  // namespace
