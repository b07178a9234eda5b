// A small open bin for the stage tests: the smoke config shrunk to a 10 x 6 base with a
// 4 d outlet, so a run of a few thousand steps takes about a second.
#pragma once
#include <string>

#include "io/config_json.hpp"

inline nlohmann::json smallBin(int particles, long steps, double sample_start_time) {
  nlohmann::json j = io::loadConfigJson(std::string(GR_SOURCE_DIR) + "/data/smoke/bin.json");
  j["particles"]["count"] = particles;
  j["bin"]["width"] = 10.0;
  j["bin"]["thickness"] = 6.0;
  j["bin"]["outlet_width"] = 4.0;
  j["run"]["steps"] = steps;
  j["run"]["sample_start_time"] = sample_start_time;
  j["coarse_grain"]["y_max"] = 20.0;
  return j;
}
