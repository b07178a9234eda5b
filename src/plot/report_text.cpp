#include "plot/report_text.hpp"

#include <cctype>
#include <cmath>

#include "io/number_text.hpp"

namespace plot {

using io::significant;

std::string gnuplotVariable(std::string key) {
  for (char& ch : key)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return key;
}

std::string macroName(const std::string& prefix, const std::string& key) {
  static const char* const kDigits[] = {"Zero", "One", "Two", "Three", "Four", "Five", "Six", "Seven", "Eight", "Nine"};
  std::string name = prefix;
  bool capital = true;
  for (char ch : key) {
    if (std::isalpha(static_cast<unsigned char>(ch))) {
      name += capital ? static_cast<char>(std::toupper(static_cast<unsigned char>(ch))) : ch;
      capital = false;
    } else if (std::isdigit(static_cast<unsigned char>(ch))) {
      name += kDigits[ch - '0'];
      capital = true;
    } else {
      capital = true;
    }
  }
  return name;
}

std::string latexEscape(const std::string& s) {
  std::string out;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const char ch = s[k];
    if (ch == '_' || ch == '%' || ch == '&' || ch == '#') out += '\\';
    if (ch == '^' || ch == '~') {
      out += ch == '^' ? "\\textasciicircum{}" : "\\textasciitilde{}";
      continue;
    }
    if (ch == '|') {  // text-mode | is not a bar in the default font encoding
      out += "$|$";
      continue;
    }
    if (ch == '<' || ch == '>') {
      const bool or_equal = k + 1 < s.size() && s[k + 1] == '=';  // "<=" and ">=" as one sign
      out += or_equal ? (ch == '<' ? "$\\leq$" : "$\\geq$") : std::string("$") + ch + "$";
      k += or_equal ? 1 : 0;
      continue;
    }
    out += ch;
  }
  return out;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t pos = s.find(from); pos != std::string::npos; pos = s.find(from, pos + to.size()))
    s.replace(pos, from.size(), to);
  return s;
}

std::string latexRange(const std::string& description) {
  std::string range = description.substr(0, description.find(", "));
  if (range.rfind("all ", 0) == 0) return "all $" + range.substr(4) + "$";
  range = replaceAll(replaceAll(range, "<=", "\\le"), ">=", "\\ge");
  return "$" + range + "$";
}

std::string publishedText(const PublishedClaim& c) {
  switch (c.kind) {
    case ClaimKind::kValue: return significant(c.value, 6);
    case ClaimKind::kUpperBound: return "< " + significant(c.value, 6);
    case ClaimKind::kLowerBound: return "> " + significant(c.value, 6);
    case ClaimKind::kRange: return significant(c.lower, 4) + " to " + significant(c.upper, 4);
  }
  return "";
}

std::string reproducedText(const Comparison& c) {
  const ReproducedNumber& r = c.reproduced;
  if (c.claim.claim.kind == ClaimKind::kRange) return significant(r.min, 4) + " to " + significant(r.max, 4);
  std::string text = significant(r.value, 4);
  if (std::isfinite(r.standard_error)) text += " +- " + significant(r.standard_error, 2);
  if (!r.bound.empty()) text += " (on its " + r.bound + " bound)";
  return text;
}

std::string toleranceText(const PublishedClaim& c) {
  std::string t;
  if (c.absolute_tolerance > 0) t += significant(c.absolute_tolerance, 3);
  if (c.relative_tolerance > 0) t += (t.empty() ? "" : " + ") + significant(100 * c.relative_tolerance, 3) + "%";
  return t.empty() ? "0" : t;
}

std::string statusText(const Comparison& c) {
  if (!c.verdict.available) return "MISSING";
  const std::string poor = c.reproduced.fit_quality.empty() ? "" : " (poor fit)";
  const std::string unsteady = c.reproduced.from_unsteady ? " (not steady)" : "";
  return (c.verdict.passed ? "pass" : "DEVIATION") + poor + unsteady;
}

}  // namespace plot
