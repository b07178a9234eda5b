#include "io/number_text.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace io {

std::string formatNumber(double x, int digits) {
  if (!std::isfinite(x)) return "NaN";
  std::ostringstream s;
  s << std::setprecision(digits) << x;
  return s.str();
}

std::string significant(double x, int digits) {
  if (!std::isfinite(x)) return "n/a";
  std::ostringstream s;
  s << std::setprecision(digits) << x;
  return s.str();
}

double parseNumber(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double value = std::numeric_limits<double>::quiet_NaN();
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(value))
    throw std::runtime_error(option + " = \"" + text + "\": must be a finite number");
  return value;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

nlohmann::json atPath(const nlohmann::json& j, const std::string& dotted) {
  const nlohmann::json* node = &j;
  std::istringstream keys(dotted);
  std::string key;
  while (std::getline(keys, key, '.')) {
    if (!node->is_object() || !node->contains(key)) return nullptr;
    node = &node->at(key);
  }
  return *node;
}

double numberOrNaN(const nlohmann::json& j) {
  return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace io
