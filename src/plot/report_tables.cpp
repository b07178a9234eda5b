#include "plot/report_tables.hpp"

#include <iomanip>
#include <map>
#include <sstream>

#include "io/number_text.hpp"
#include "plot/report_numbers.hpp"
#include "plot/report_text.hpp"

namespace plot {

using io::significant;

TextAndLatex verifyTable(const std::vector<Comparison>& rows, const std::string& profile, const std::string& against) {
  std::ostringstream text, tex;
  std::size_t passed = 0, missing = 0, poor = 0;
  text << "# verify (" << profile << " profile): reproduced vs " << against << "\n";
  const bool published = against.rfind("published", 0) == 0;  // else the project's own targets
  text << std::left << std::setw(34) << "# claim" << std::setw(16) << (published ? "published" : "target")
       << std::setw(28) << "reproduced"
       << std::setw(14) << "tolerance" << "status\n";
  tex << "\\begin{tabular}{llllll}\n\\toprule\nClaim & " << (published ? "Published" : "Target")
      << " & Reproduced & Tolerance & Status & Source \\\\\n\\midrule\n";
  for (const Comparison& c : rows) {
    passed += c.verdict.passed ? 1 : 0;
    missing += c.verdict.available ? 0 : 1;
    poor += c.reproduced.fit_quality.empty() ? 0 : 1;
    text << std::left << std::setw(34) << c.claim.name << std::setw(16) << publishedText(c.claim.claim) << std::setw(28)
         << reproducedText(c) << std::setw(14) << toleranceText(c.claim.claim) << statusText(c) << "\n";
    tex << latexEscape(c.claim.description) << " & " << latexEscape(publishedText(c.claim.claim)) << " & "
        << replaceAll(latexEscape(reproducedText(c)), "+-", "$\\pm$") << " & " << latexEscape(toleranceText(c.claim.claim))
        << " & " << (c.verdict.passed && c.reproduced.fit_quality.empty() ? "pass" : "\\textbf{" + statusText(c) + "}")
        << " & " << latexEscape(c.claim.cite) << " \\\\\n";
  }
  text << "# " << passed << " of " << rows.size() << " claims within tolerance; " << rows.size() - passed
       << " deviations listed above (" << missing << " missing); " << poor << " from fits that fit poorly\n";
  tex << "\\bottomrule\n\\end{tabular}\n";
  return {text.str(), tex.str()};
}

TextAndLatex phiTable(const nlohmann::json& fits_bin, const nlohmann::json& fits_incline,
                      const std::vector<Claim>& claims) {
  struct Row {
    std::string label, latex_label;
    const nlohmann::json* fits;
    std::string fit, published_prefix;
  };
  const std::vector<Row> rows = {
      {"Inclined surface flow", "Inclined surface flow", &fits_incline, "phi", "table1_incline"},
      {"Bin flow (I <= 0.03)", "Bin flow ($I\\leq 0.03$)", &fits_bin, "phi_low_I", "table1_bin_low_I"},
      {"Bin flow (I > 0.03)", "Bin flow ($I > 0.03$)", &fits_bin, "phi_high_I", "table1_bin_high_I"}};
  std::map<std::string, double> pub;
  for (const Claim& c : claims) pub[c.name] = c.claim.value;
  std::ostringstream text, tex;
  text << "# Table 1: phi = phi_m - r I^s; reproduced value +- se [published]\n"
       << std::left << std::setw(24) << "# system" << std::setw(28) << "phi_m" << std::setw(28) << "r" << "s\n";
  tex << "\\begin{tabular}{lccc}\n\\toprule\n & $\\phi_m$ & $r$ & $s$ \\\\\n\\midrule\n";
  for (const Row& row : rows) {
    text << std::left << std::setw(24) << row.label;
    tex << row.latex_label;
    for (const std::string p : {"phi_m", "r", "s"}) {
      const ReproducedNumber r = fitParameter(*row.fits, row.fit, p);
      const auto it = pub.find(row.published_prefix + "_" + p);
      const std::string published_value = it == pub.end() ? "n/a" : significant(it->second, 4);
      // a parameter held on its bound has no se: the cell says which bound instead
      const bool held = !r.bound.empty();
      const std::string cell =
          significant(r.value, 3) + (held ? " (" + r.bound + " bound)" : " +- " + significant(r.standard_error, 2));
      text << std::setw(28) << (cell + " [" + published_value + "]");
      tex << " & $" << significant(r.value, 3)
          << (held ? "$ (" + r.bound + " bound)" : " \\pm " + significant(r.standard_error, 2) + "$") << " ("
          << published_value << ")";
    }
    text << "\n";
    tex << " \\\\\n";
  }
  tex << "\\bottomrule\n\\end{tabular}\n";
  return {text.str(), tex.str()};
}

}  // namespace plot
