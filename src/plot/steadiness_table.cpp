#include "plot/steadiness_table.hpp"

#include <algorithm>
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

// "steady at t = 40"; a fill per member: "10 fills, steady at t = 35-45" or
// "10 fills, 2 not steady by t = 200".
std::string spinUp(const CaseSteadiness& c) {
  if (c.spin_ups.empty()) return "none (from rest)";
  double earliest = INFINITY, latest = -INFINITY, cap = -INFINITY;
  std::size_t unsteady = 0;
  for (const SpinUpVerdict& v : c.spin_ups) {
    if (v.steady) {
      earliest = std::min(earliest, v.steady_time);
      latest = std::max(latest, v.steady_time);
    } else {
      ++unsteady;
      cap = std::max(cap, v.end_time);
    }
  }
  const std::string fills = c.spin_ups.size() > 1 ? std::to_string(c.spin_ups.size()) + " fills, " : "";
  if (unsteady > 0)
    return fills + (c.spin_ups.size() > 1 ? std::to_string(unsteady) + " " : "") + "not steady by t = " + fixed(cap, 0);
  const std::string range = fixed(earliest, 0) + (latest > earliest ? "-" + fixed(latest, 0) : "");
  return fills + "steady at t = " + range;
}

std::string latexName(std::string name) {
  for (std::size_t k = name.find('_'); k != std::string::npos; k = name.find('_', k + 2)) name.replace(k, 1, "\\_");
  return name;
}

// The members' mean drift of one series in % per 100 time units, "+1.23 +- 0.45"
// (flagged "!" beyond the limit), "-" where the case has no such series.
std::string ensembleDrift(const CaseSteadiness& c, const std::string& series, const std::string& plus_minus) {
  for (const SeriesDrift& d : c.ensemble)
    if (d.name == series) {
      if (std::isnan(d.standard_error)) return "undetermined";
      std::ostringstream s;
      s << std::showpos << std::fixed << std::setprecision(2) << 1e4 * d.mean_rate << std::noshowpos << plus_minus
        << 1e4 * d.standard_error << (d.steady ? "" : " !");
      return s.str();
    }
  return "-";
}

const char* kSeries[] = {"kinetic_energy", "mean_speed", "discharge_rate"};

}  // namespace

std::string steadinessText(const std::vector<CaseSteadiness>& cases) {
  std::ostringstream s;
  s << "# case | spin-up | members admitted | own windows steady (alone) | max |kinetic energy drift| % | "
       "max |mean speed drift| % | members' mean drift %/100 t.u. of kinetic energy | mean speed | discharge | "
       "window | steady\n";
  for (const CaseSteadiness& c : cases) {
    s << c.name << " | " << spinUp(c) << " | " << c.admitted_members << "/" << c.members << " | "
      << c.own_window_steady_members << "/" << c.members << " | " << percent(c.max_kinetic_energy_drift) << " | "
      << percent(c.max_mean_speed_drift);
    for (const char* series : kSeries) s << " | " << ensembleDrift(c, series, " +- ");
    s << " | " << fixed(c.window_start, 1) << "-" << fixed(c.window_end, 1) << " | " << (c.steady ? "yes" : "NO")
      << "\n";
  }
  return s.str();
}

std::string steadinessLatex(const std::vector<CaseSteadiness>& cases) {
  std::ostringstream s;
  s << "\\begin{tabular}{llccccccc}\n\\toprule\n"
    << "case & spin-up & own windows & $\\max|\\Delta E_k|/E_k$ & $\\max|\\Delta \\bar v|/\\bar v$ & "
    << "$\\langle r_{E_k}\\rangle$ & $\\langle r_{\\bar v}\\rangle$ & $\\langle r_{Q}\\rangle$ & steady \\\\\n"
    << "\\midrule\n";
  for (const CaseSteadiness& c : cases) {
    s << latexName(c.name) << " & " << spinUp(c) << " & " << c.own_window_steady_members << "/" << c.members << " & "
      << percent(c.max_kinetic_energy_drift) << "\\,\\% & " << percent(c.max_mean_speed_drift) << "\\,\\%";
    for (const char* series : kSeries) s << " & " << ensembleDrift(c, series, " $\\pm$ ");
    s << " & " << (c.steady ? "yes" : "\\textbf{no}") << " \\\\\n";
  }
  s << "\\bottomrule\n\\end{tabular}\n";
  return s.str();
}

std::string steadinessWindows(const std::vector<CaseSteadiness>& cases) {
  std::ostringstream s;
  s << "# index case steady spin_up_steady_time spin_up_end_time window_start window_end\n";
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const CaseSteadiness& c = cases[k];
    const SpinUpVerdict first = c.spin_ups.empty() ? SpinUpVerdict{} : c.spin_ups.front();
    s << k << " " << c.name << " " << (c.steady ? 1 : 0) << " " << (first.steady ? first.steady_time : -1.0) << " "
      << first.end_time << " " << c.window_start << " " << c.window_end << "\n";
  }
  return s.str();
}

}  // namespace plot
