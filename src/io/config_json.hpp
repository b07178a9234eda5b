// JSON <-> the typed simulation config (dem::SimulationConfig). Every key is required,
// an unknown key is refused ("_doc" keys hold documentation and are skipped), types are
// checked, then dem::validate() checks the ranges. Errors are dem::ConfigError naming
// the key, its value and what is allowed.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "dem/simulation_config.hpp"

namespace io {

dem::SimulationConfig simulationConfigFromJson(const nlohmann::json& j);
nlohmann::json toJson(const dem::SimulationConfig& config);
// Reads and parses a config file; a malformed file is a ConfigError naming it.
dem::SimulationConfig loadSimulationConfig(const std::string& path);

}  // namespace io
