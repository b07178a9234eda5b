// The report's names and texts: LaTeX macro names, gnuplot variable names, escaping,
// and how a claim and its reproduced number read in the verify table.
#pragma once
#include <string>

#include "plot/published_claims.hpp"

namespace plot {

// "incline.jop.I0" -> "incline_jop_I0"
std::string gnuplotVariable(std::string key);
// A LaTeX macro name from any key: letters kept, words capitalised, digits spelled
// ("rep", "bin.phi_low_I.r" -> "repBinPhiLowIR"; "D6" -> "DSix").
std::string macroName(const std::string& prefix, const std::string& key);
// _ % & # escaped, ^ ~ as text, < > <= >= as math signs.
std::string latexEscape(const std::string& s);
std::string replaceAll(std::string s, const std::string& from, const std::string& to);
// The range part of a fit's filter description in LaTeX: "I > 0.02, se/|mu| < 0.2"
// -> "$I > 0.02$"; "all I" -> "all $I$".
std::string latexRange(const std::string& description);

std::string publishedText(const PublishedClaim& c);  // "0.256", "< 0.15", "0.15 to 0.35"
std::string reproducedText(const Comparison& c);     // "0.25 +- 0.01 (on its lower bound)"
std::string toleranceText(const PublishedClaim& c);  // "0.01 + 5%"
// "pass", "DEVIATION" or "MISSING"; a number from a poor fit adds " (poor fit)".
std::string statusText(const Comparison& c);

}  // namespace plot
