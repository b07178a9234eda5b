// Numbers as text and back, one way for every stage: a formatter whose missing value
// is "NaN" (data files) or "n/a" (report text), and a parser that refuses what is not
// a whole finite number, naming the option.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace io {

std::string formatNumber(double x, int digits = 8);   // NaN/inf -> "NaN"
std::string significant(double x, int digits);         // NaN/inf -> "n/a"
// `text` as a finite number; throws "OPTION = "text": must be a finite number".
double parseNumber(const std::string& text, const std::string& option);
// "a,b,,c" -> {a, b, c}
std::vector<std::string> splitList(const std::string& text);

// j at a dotted path ("fits.jop.params.mu_s.value"), null when a key is missing.
nlohmann::json atPath(const nlohmann::json& j, const std::string& dotted);
double numberOrNaN(const nlohmann::json& j);

}  // namespace io
