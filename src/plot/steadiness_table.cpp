#include "plot/steadiness_table.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace plot {

namespace {

std::string fixed(double x, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

std::string percent(double x) { return std::isnan(x) ? "n/a" : fixed(100.0 * x, 2); }

std::string spinUp(const CaseSteadiness& c) {
  if (!c.branched) return "none (from rest)";
  if (c.spin_up_steady) return "steady at t = " + fixed(c.spin_up_steady_time, 0);
  return "not steady by t = " + fixed(c.spin_up_end_time, 0);
}

std::string latexName(std::string name) {
  for (std::size_t k = name.find('_'); k != std::string::npos; k = name.find('_', k + 2)) name.replace(k, 1, "\\_");
  return name;
}

}  // namespace

std::string steadinessText(const std::vector<CaseSteadiness>& cases) {
  std::ostringstream s;
  s << "# case | spin-up | steady members | max |kinetic energy drift| % | max |mean speed drift| % | window | steady\n";
  for (const CaseSteadiness& c : cases)
    s << c.name << " | " << spinUp(c) << " | " << c.steady_members << "/" << c.members << " | "
      << percent(c.max_kinetic_energy_drift) << " | " << percent(c.max_mean_speed_drift) << " | "
      << fixed(c.window_start, 1) << "-" << fixed(c.window_end, 1) << " | " << (c.steady() ? "yes" : "NO") << "\n";
  return s.str();
}

std::string steadinessLatex(const std::vector<CaseSteadiness>& cases) {
  std::ostringstream s;
  s << "\\begin{tabular}{llcccc}\n\\toprule\n"
    << "case & spin-up & steady members & $\\max|\\Delta E_k|/E_k$ & $\\max|\\Delta \\bar v|/\\bar v$ & steady \\\\\n"
    << "\\midrule\n";
  for (const CaseSteadiness& c : cases)
    s << latexName(c.name) << " & " << spinUp(c) << " & " << c.steady_members << "/" << c.members << " & "
      << percent(c.max_kinetic_energy_drift) << "\\,\\% & " << percent(c.max_mean_speed_drift) << "\\,\\% & "
      << (c.steady() ? "yes" : "\\textbf{no}") << " \\\\\n";
  s << "\\bottomrule\n\\end{tabular}\n";
  return s.str();
}

std::string steadinessWindows(const std::vector<CaseSteadiness>& cases) {
  std::ostringstream s;
  s << "# index case steady spin_up_steady_time spin_up_end_time window_start window_end\n";
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const CaseSteadiness& c = cases[k];
    s << k << " " << c.name << " " << (c.steady() ? 1 : 0) << " " << c.spin_up_steady_time << " "
      << c.spin_up_end_time << " " << c.window_start << " " << c.window_end << "\n";
  }
  return s.str();
}

}  // namespace plot
