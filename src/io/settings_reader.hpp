// Typed reads of a stage's JSON settings block (data/fit.json, data/continuum.json):
// every error names the file's key, its value and what is allowed ("settings
// bin.jop.I_at_most = "x" must be a number"). "_doc" keys hold documentation.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace io::settings {

// Throws when j is not an object or holds a key outside `known`.
void requireKnownKeys(const nlohmann::json& j, const std::string& where, const std::vector<std::string>& known);
// j[key] as a number; `fallback` when absent or null.
double optionalNumber(const nlohmann::json& j, const std::string& key, double fallback, const std::string& where);
// j[key] as a number; throws when absent.
double requiredNumber(const nlohmann::json& j, const std::string& key, const std::string& where);
bool optionalFlag(const nlohmann::json& j, const std::string& key, bool fallback, const std::string& where);
// [lower, upper] of two numbers.
std::pair<double, double> numberPair(const nlohmann::json& j, const std::string& where);
// `section.key=value` applied to j (value parsed as JSON, else taken as a string); the
// key must already exist, so a typo is an error (std::invalid_argument naming it).
void applyOverride(nlohmann::json& j, const std::string& assignment);

}  // namespace io::settings
