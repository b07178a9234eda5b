// Config errors (every bad input names the key, its value and the allowed
// range, and stops): a table of mutations of a valid config, each refused.
#include <gtest/gtest.h>

#include "scratch_dir.hpp"

#include <filesystem>

#include <fstream>
#include <string>
#include <vector>

#include "io/config_json.hpp"

using nlohmann::json;

namespace {

json validBin() {
  return json::parse(R"({
    "system": "bin",
    "particles": {"count": 10000, "diameter_min": 0.9, "diameter_max": 1.1, "density": 1.0},
    "contact": {"stiffness": 1e6, "restitution": 0.9, "friction": 0.4, "tangential_damping_ratio": 1.0,
                "damping_model": "per_pair"},
    "bin": {"width": 30.0, "thickness": 8.0, "outlet_width": 8.0,
            "reinsert_min_height": 1.0, "reinsert_max_height": 6.0, "exit_depth": 2.0},
    "run": {"dt": 1e-4, "steps": 1000000, "gravity": 1.0, "skin": 0.2, "fill_spacing": 1.25,
            "sample_start_time": 50.0, "sample_interval_steps": 100, "timeseries_interval_steps": 1000,
            "frame_interval_steps": 0, "branch_velocity_noise": 1e-3},
    "steady": {"window": 20.0, "max_drift_rate": 2e-4, "significance": 3.0, "check_interval": 5.0,
               "max_remaining": 0.0, "remaining_significance": 1.0, "approach_windows": 4.0, "extrapolate_at": 0.0},
    "coarse_grain": {"width": 1.0, "spacing": 1.0, "y_max": 48.0, "profile_bin": 0.05}
  })");
}

json validIncline() {
  json j = validBin();
  j.erase("bin");
  j["system"] = "incline";
  j["particles"]["count"] = 5000;
  j["incline"] = {{"length", 15.0}, {"width", 8.0}, {"angle_deg", 22.5}, {"base_thickness", 1.2}, {"base_seed", 1}};
  return j;
}

struct BadCase {
  std::string what;
  std::string assignment;  // section.key=value applied to the valid config
  std::string expected;    // part of the message
};

}  // namespace

TEST(Config, ValidConfigsParseAndRoundTrip) {
  const dem::SimulationConfig bin = io::simulationConfigFromJson(validBin());
  EXPECT_EQ(bin.bin.outlet_width, 8.0);
  // toJson gives back an equivalent config (the manifest's resolved config)
  EXPECT_EQ(io::toJson(io::simulationConfigFromJson(io::toJson(bin))), io::toJson(bin));
  const dem::SimulationConfig incline = io::simulationConfigFromJson(validIncline());
  EXPECT_EQ(incline.incline.angle_deg, 22.5);
}

TEST(Config, EachBadValueIsRefusedWithItsKeyValueAndRange) {
  const std::vector<BadCase> cases = {
      {"dt too large for the contact", "run.dt=0.001", "run.dt = 0.001 is out of range"},
      {"outlet as wide as the bin", "bin.outlet_width=30", "bin.outlet_width = 30"},
      {"negative outlet", "bin.outlet_width=-1", "bin.outlet_width = -1"},
      {"more particles than fit", "particles.count=2000000", "particles.count = 2e+06"},
      {"zero particles", "particles.count=0", "particles.count = 0"},
      {"restitution above 1", "contact.restitution=1.5", "contact.restitution = 1.5"},
      {"negative friction", "contact.friction=-0.1", "contact.friction = -0.1"},
      {"negative stiffness", "contact.stiffness=-5", "contact.stiffness = -5"},
      {"inverted diameters", "particles.diameter_max=0.5", "particles.diameter_max = 0.5"},
      {"zero density", "particles.density=0", "particles.density = 0"},
      {"sampling after the end", "run.sample_start_time=1000", "run.sample_start_time = 1000"},
      {"zero sampling interval", "run.sample_interval_steps=0", "run.sample_interval_steps = 0"},
      {"band upside down", "bin.reinsert_max_height=0.5", "bin.reinsert_max_height = 0.5"},
      {"exit inside the edges", "bin.exit_depth=0.2", "bin.exit_depth = 0.2"},
      {"box wider than the grid", "coarse_grain.spacing=2", "coarse_grain.spacing = 2"},
      {"grid spacing not dividing W", "coarse_grain.spacing=0.7", "coarse_grain.spacing = 0.7"},
      {"wrong type", "run.steps=\"many\"", "run.steps = \"many\" must be an integer"},
      {"float where integer", "run.steps=1.5", "run.steps = 1.5 must be an integer"},
      {"unknown damping model", "contact.damping_model=\"viscous\"", "contact.damping_model = \"viscous\""},
      {"unknown system", "system=\"hopper\"", "system = \"hopper\" is not allowed"},
      {"negative branch noise", "run.branch_velocity_noise=-1", "run.branch_velocity_noise = -1"},
      {"window of a few records", "steady.window=1", "steady.window = 1 is out of range"},
      {"no drift allowed", "steady.max_drift_rate=0", "steady.max_drift_rate = 0"},
      {"checks rarer than the window", "steady.check_interval=50", "steady.check_interval = 50"},
      {"a remaining approach over 100 %", "steady.max_remaining=2", "steady.max_remaining = 2 is out of range"},
      {"a gap judged at a negative k", "steady.remaining_significance=-1", "steady.remaining_significance = -1"},
      {"an approach over no window", "steady.approach_windows=0.5", "steady.approach_windows = 0.5"},
      {"an extrapolation at the start", "steady.extrapolate_at=1", "steady.extrapolate_at = 1"},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.what);
    json j = validBin();
    io::applyOverride(j, c.assignment);
    try {
      io::simulationConfigFromJson(j);
      ADD_FAILURE() << "accepted: " << c.assignment;
    } catch (const dem::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
    }
  }
}

TEST(Config, InclineAngleOutsideZeroToFortyFiveIsRefused) {
  for (double angle : {-1.0, 46.0}) {
    json j = validIncline();
    j["incline"]["angle_deg"] = angle;
    EXPECT_THROW(io::simulationConfigFromJson(j), dem::ConfigError);
  }
}

TEST(Config, UnknownAndMissingKeysAreRefused) {
  json unknown = validBin();
  unknown["run"]["dtt"] = 1e-4;
  try {
    io::simulationConfigFromJson(unknown);
    ADD_FAILURE();
  } catch (const dem::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key run.dtt"), std::string::npos);
  }
  json missing = validBin();
  missing["contact"].erase("friction");
  try {
    io::simulationConfigFromJson(missing);
    ADD_FAILURE();
  } catch (const dem::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("missing key contact.friction"), std::string::npos);
  }
  // the gap's significance is stated where the gap is judged, and may be left out where not
  json unjudged = validBin();
  unjudged["steady"].erase("remaining_significance");
  EXPECT_NO_THROW(io::simulationConfigFromJson(unjudged));
  json judged = unjudged;
  judged["steady"]["max_remaining"] = 0.01;
  try {
    io::simulationConfigFromJson(judged);
    ADD_FAILURE();
  } catch (const dem::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("missing key steady.remaining_significance"), std::string::npos);
  }
  json doc = validBin();
  doc["_doc"] = "documentation is allowed";
  EXPECT_NO_THROW(io::simulationConfigFromJson(doc));
  json typo = validBin();
  EXPECT_THROW(io::applyOverride(typo, "bin.outlet=6"), dem::ConfigError);  // no such key
}

TEST(Config, MalformedJsonFileNamesTheFile) {
  const std::string path = scratch() + "/malformed.json";
  std::ofstream(path) << "{\"system\": \"bin\", ";
  try {
    io::loadSimulationConfig(path);
    ADD_FAILURE();
  } catch (const dem::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos);
  }
  EXPECT_THROW(io::loadSimulationConfig(scratch() + "/does-not-exist.json"), dem::ConfigError);
}
