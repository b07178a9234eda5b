#include "plot/report_tables.hpp"

#include <cmath>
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
        << " & " << (c.verdict.passed && c.reproduced.fit_quality.empty() && !c.reproduced.from_unsteady ? "pass" : "\\textbf{" + statusText(c) + "}")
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

namespace {

// The incline parameters compared across protocols: fit, parameter, LaTeX label.
struct ProtocolRow {
  const char *fit, *param, *latex;
};
const ProtocolRow kProtocolRows[] = {
    {"eta_hat", "m", "$1/\\hat\\eta = m I^n$: $m$"}, {"eta_hat", "n", "$n$"},
    {"profile_joint", "n", "$v_x(y)$ profile: $n$"},     {"phi", "phi_m", "$\\phi = \\phi_m - r I^s$: $\\phi_m$"},
    {"phi", "r", "$r$"},                                 {"phi", "s", "$s$"},
    {"u_bar", "g", "$\\bar u^2$: $g$"},                {"u_bar", "h", "$h$"},
    {"eta_bar", "a", "$1/\\bar\\eta$: $a$"},         {"eta_bar", "b", "$b$"},
    {"jop", "mu_s", "$\\mu(I)$: $\\mu_s$"},          {"jop", "mu_m", "$\\mu_m$"},
    {"jop", "I0", "$I_0$"}};

// The fit stage's goodness.reduced_chi2, as the report's macros give it.
std::string reducedChiSquared(const nlohmann::json& fits, const std::string& fit) {
  const nlohmann::json reduced = io::atPath(fits, "fits." + fit + ".goodness.reduced_chi2");
  return reduced.is_number() ? significant(reduced.get<double>(), 3) : "n/a";
}

// "value +- se", the bound it is held on, or "n/a".
std::string protocolCell(const nlohmann::json& fits, const std::string& fit, const std::string& param,
                         const std::string& plus_minus) {
  const ReproducedNumber r = fitParameter(fits, fit, param);
  if (std::isnan(r.value)) return "n/a";
  if (!r.bound.empty()) return significant(r.value, 4) + " (" + r.bound + " bound)";
  return significant(r.value, 4) + plus_minus + significant(r.standard_error, 2);
}

// What a column's fits rest on: "steady", or how many of their cases were not.
std::string protocolLabel(const nlohmann::json& fits) {
  if (!fits.is_object()) return "not run";
  const std::size_t cases = fits.value("inputs", nlohmann::json::array()).size();
  const std::size_t unsteady = fits.value("included_unsteady", nlohmann::json::array()).size();
  if (unsteady == 0) return std::to_string(cases) + " cases, steady";
  return std::to_string(unsteady) + " of " + std::to_string(cases) + " cases NOT steady";
}

}  // namespace

TextAndLatex protocolTable(const nlohmann::json& steady, const nlohmann::json& literal,
                           const std::vector<Claim>& claims) {
  std::map<std::string, double> pub;
  for (const Claim& c : claims) pub[c.source] = c.claim.value;
  std::ostringstream text, tex;
  text << "# The incline's correlations: steady state (" << protocolLabel(steady) << ") | paper's protocol ("
       << protocolLabel(literal) << ")\n"
       << "# fit parameter | steady value +- se (chi2/dof) | paper's protocol value +- se (chi2/dof) | published\n";
  tex << "\\begin{tabular}{lccc}\n\\toprule\n & steady state & paper's protocol & published \\\\\n"
      << " & {\\small " << protocolLabel(steady) << "} & {\\small " << protocolLabel(literal)
      << "} & \\\\\n\\midrule\n";
  for (const ProtocolRow& row : kProtocolRows) {
    const auto it = pub.find(std::string("incline.") + row.fit + "." + row.param);
    const std::string published = it == pub.end() ? "n/a" : significant(it->second, 4);
    auto column = [&](const nlohmann::json& fits, const std::string& pm) {
      if (!fits.is_object()) return std::string("n/a");
      return protocolCell(fits, row.fit, row.param, pm) + " (" + reducedChiSquared(fits, row.fit) + ")";
    };
    text << row.fit << " " << row.param << " | " << column(steady, " +- ") << " | " << column(literal, " +- ")
         << " | " << published << "\n";
    tex << row.latex << " & " << column(steady, " $\\pm$ ") << " & " << column(literal, " $\\pm$ ") << " & "
        << published << " \\\\\n";
  }
  tex << "\\bottomrule\n\\end{tabular}\n";
  return {text.str(), tex.str()};
}

TextAndLatex deviationTable(const std::vector<DeviationDiagnosis>& rows, const std::string& profile) {
  std::ostringstream text, tex;
  text << "# deviations (" << profile << " profile): what each is due to, measured\n"
       << "# claim | cause | measurement\n";
  const std::string column = ">{\\raggedright\\arraybackslash}p";  // ragged: long words in narrow columns
  tex << "\\begin{tabular}{" << column << "{0.17\\textwidth}" << column << "{0.22\\textwidth}" << column
      << "{0.55\\textwidth}}\n\\toprule\n"
      << "Claim & Due to & Measured \\\\\n\\midrule\n";
  for (const DeviationDiagnosis& d : rows) {
    text << d.claim << " | " << d.cause << " | " << d.measurement << "\n";
    tex << latexEscape(d.description) << " & " << latexEscape(d.cause) << " & " << latexEscape(d.measurement)
        << " \\\\\n";
  }
  if (rows.empty()) tex << "\\multicolumn{3}{l}{every claim within tolerance} \\\\\n";
  tex << "\\bottomrule\n\\end{tabular}\n";
  text << "# " << rows.size() << " deviations\n";
  return {text.str(), tex.str()};
}

}  // namespace plot
