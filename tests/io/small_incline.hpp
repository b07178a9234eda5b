// A small inclined layer for the stage tests: the smoke config shrunk to 300 particles on
// an 8 x 5 base, recorded every `record_steps`, so a spin-up of 1e4 steps takes a second.
#pragma once
#include <string>

#include "io/config_json.hpp"

inline nlohmann::json smallIncline(long steps, long record_steps) {
  nlohmann::json j = io::loadConfigJson(std::string(GR_SOURCE_DIR) + "/data/smoke/incline.json");
  j["particles"]["count"] = 300;
  j["incline"]["length"] = 8.0;
  j["incline"]["width"] = 5.0;
  j["run"]["steps"] = steps;
  j["run"]["sample_start_time"] = 0.2;
  j["run"]["timeseries_interval_steps"] = record_steps;
  j["coarse_grain"]["y_max"] = 20.0;
  return j;
}

// ... extrapolated once at 2 windows of 0.5 (t = 1), with a gap limit it cannot meet.
inline nlohmann::json smallExtrapolatedIncline(long steps) {
  nlohmann::json j = smallIncline(steps, 100);
  j["steady"]["window"] = 0.5;
  j["steady"]["check_interval"] = 0.1;
  j["steady"]["max_remaining"] = 1e-4;
  j["steady"]["remaining_significance"] = 1.0;
  j["steady"]["extrapolate_at"] = 2.0;
  return j;
}
