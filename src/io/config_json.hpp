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
// Reads a config file as JSON; a malformed file is a ConfigError naming it.
nlohmann::json loadConfigJson(const std::string& path);
// Applies "section.key=value" (value parsed as JSON, else taken as a string) to a
// config, so one base file per system serves every case (e.g. bin.outlet_width=6).
// The key must already exist: a typo is a ConfigError, not a silent new key.
void applyOverride(nlohmann::json& config, const std::string& assignment);
// Reads, overrides, parses and validates; errors name the file.
dem::SimulationConfig loadSimulationConfig(const std::string& path);

}  // namespace io
