#include "io/settings_reader.hpp"

#include <stdexcept>

namespace io::settings {

using nlohmann::json;

void requireKnownKeys(const json& j, const std::string& where, const std::vector<std::string>& known) {
  if (!j.is_object()) throw std::runtime_error("settings " + where + " must be an object");
  for (const auto& [key, value] : j.items()) {
    if (key.rfind("_doc", 0) == 0) continue;
    bool found = false;
    for (const std::string& k : known) found = found || k == key;
    if (!found) throw std::runtime_error("settings " + where + ": unknown key '" + key + "'");
  }
}

double optionalNumber(const json& j, const std::string& key, double fallback, const std::string& where) {
  if (!j.contains(key) || j.at(key).is_null()) return fallback;
  if (!j.at(key).is_number())
    throw std::runtime_error("settings " + where + "." + key + " = " + j.at(key).dump() + " must be a number");
  return j.at(key).get<double>();
}

double requiredNumber(const json& j, const std::string& key, const std::string& where) {
  if (!j.contains(key) || !j.at(key).is_number()) {
    throw std::runtime_error("settings " + where + "." + key + " = " +
                             (j.contains(key) ? j.at(key).dump() : std::string("(missing)")) + " must be a number");
  }
  return j.at(key).get<double>();
}

bool optionalFlag(const json& j, const std::string& key, bool fallback, const std::string& where) {
  if (!j.contains(key)) return fallback;
  if (!j.at(key).is_boolean())
    throw std::runtime_error("settings " + where + "." + key + " = " + j.at(key).dump() + " must be true or false");
  return j.at(key).get<bool>();
}

std::pair<double, double> numberPair(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    throw std::runtime_error("settings " + where + " = " + j.dump() + " must be [lower, upper]");
  return {j[0].get<double>(), j[1].get<double>()};
}

void applyOverride(nlohmann::json& j, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument("override \"" + assignment + "\" must read section.key=value");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  nlohmann::json* node = &j;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!node->is_object() || !node->contains(part))
      throw std::invalid_argument("override of unknown key " + key + " (no \"" + part + "\" in the config)");
    node = &(*node)[part];
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  try {
    *node = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error&) {
    *node = text;
  }
}

}  // namespace io::settings
