#include "io/continuum_output.hpp"

#include <chrono>
#include <iostream>

#include "io/continuum_laws.hpp"
#include "io/settings_reader.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace io {

double binSpeed(const continuum::BinFlowResult& r, std::size_t k) {
  return std::hypot(r.velocity[2 * k], r.velocity[2 * k + 1]);
}

std::string inclineProfilesText(const std::vector<double>& angles,
                                const std::vector<continuum::InclinedFlowProfile>& profiles, int samples) {
  std::ostringstream text;
  for (std::size_t a = 0; a < profiles.size(); ++a) {
    text << (a ? "\n\n" : "") << "# y v_x(y), theta = " << angles[a] << " deg (continuum, H = " << profiles[a].layer_height
         << ")\n";
    for (int k = 0; k < samples; ++k)
      text << continuumNumber(profiles[a].height[k]) << " " << continuumNumber(profiles[a].velocity[k]) << "\n";
  }
  return text.str();
}

void writeBinSolution(H5Writer& h5, const std::string& name, const continuum::BinFlowResult& r) {
  const continuum::MacGrid& g = r.grid;
  std::vector<double> x, y;
  for (int i = 0; i < g.nx; ++i) x.push_back(g.cellX(i));
  for (int j = 0; j < g.ny; ++j) y.push_back(g.cellY(j));
  const Shape field = {static_cast<std::size_t>(g.ny), static_cast<std::size_t>(g.nx)};
  h5.writeDoubles(name + "grid/x", x, {x.size()});
  h5.writeDoubles(name + "grid/y", y, {y.size()});
  h5.writeDoubles(name + "velocity", r.velocity, {field[0], field[1], 2});
  h5.writeDoubles(name + "pressure", r.pressure, field);
  h5.writeDoubles(name + "viscosity", r.viscosity, field);
  h5.writeDoubles(name + "shear_rate", r.shear_rate, field);
  h5.writeDoubles(name + "inertial_number", r.inertial_number, field);
  h5.writeDoubles(name + "solid_fraction", r.solid_fraction, field);
  h5.writeDoubles(name + "outlet/x", r.outlet_x, {r.outlet_x.size()});
  h5.writeDoubles(name + "outlet/v_y", r.outlet_velocity, {r.outlet_velocity.size()});
  h5.writeScalar(name + "mass_flow_rate_per_thickness", r.mass_flow_rate_per_thickness);
  h5.writeScalar(name + "mass_flow_rate", r.mass_flow_rate);
  h5.writeScalar(name + "volume_flow_rate", r.inflow_volume_rate);
  h5.writeScalar(name + "iterations", r.iterations);
  h5.writeScalar(name + "converged", r.converged ? 1.0 : 0.0);
  h5.writeDoubles(name + "picard_change", r.change_history, {r.change_history.size()});
  h5.writeDoubles(name + "picard_inflow", r.inflow_history, {r.inflow_history.size()});
  h5.writeScalar(name + "iteration_spread", r.iteration_spread);
  h5.writeDoubles(name + "base/x", r.base_x, {r.base_x.size()});
  h5.writeDoubles(name + "base/slip_velocity", r.base_slip_velocity, {r.base_slip_velocity.size()});
  h5.writeDoubles(name + "base/shear_stress", r.base_shear_stress, {r.base_shear_stress.size()});
}

std::vector<std::pair<std::string, std::string>> binSolutionTexts(const continuum::BinFlowResult& r, double outlet) {
  const auto fmt = continuumNumber;
  const auto speed = binSpeed;
  const continuum::MacGrid& g = r.grid;
  std::vector<double> x, y;
  for (int i = 0; i < g.nx; ++i) x.push_back(g.cellX(i));
  for (int j = 0; j < g.ny; ++j) y.push_back(g.cellY(j));
  std::ostringstream f, o, c;
  f << "# x y v_x v_y |v| P eta phi I  (D_o = " << outlet << "; blank line between rows of y)\n";
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t k = g.cell(i, j);
      f << fmt(x[i]) << " " << fmt(y[j]) << " " << fmt(r.velocity[2 * k]) << " " << fmt(r.velocity[2 * k + 1]) << " "
        << fmt(speed(r, k)) << " " << fmt(r.pressure[k]) << " " << fmt(r.viscosity[k]) << " "
        << fmt(r.solid_fraction[k]) << " " << fmt(r.inertial_number[k]) << "\n";
    }
    f << "\n";
  }
  o << "# x v_y on the open base faces (D_o = " << outlet << ")\n";
  for (std::size_t k = 0; k < r.outlet_x.size(); ++k)
    o << fmt(r.outlet_x[k]) << " " << fmt(r.outlet_velocity[k]) << "\n";
  // Centreline: the column whose centre is nearest x = 0 (on x = 0 itself when D_o/dx is odd).
  int centre = 0;
  for (int i = 0; i < g.nx; ++i) centre = std::abs(x[i]) < std::abs(x[centre]) ? i : centre;
  c << "# y v_y at x = " << x[centre] << " (D_o = " << outlet << ")\n";
  for (int j = 0; j < g.ny; ++j) c << fmt(y[j]) << " " << fmt(r.velocity[2 * g.cell(centre, j) + 1]) << "\n";
  return {{"_field.dat", f.str()}, {"_outlet.dat", o.str()}, {"_centreline.dat", c.str()}};
}

void writeSensitivity(H5Writer& h5, const std::vector<continuum::SensitivityRow>& rows) {
  std::vector<double> rate, change, converged, spread;
  for (const continuum::SensitivityRow& r : rows) {
    rate.push_back(r.mass_flow_rate);
    change.push_back(r.relative_change);
    converged.push_back(r.converged ? 1.0 : 0.0);
    spread.push_back(r.iteration_spread);
  }
  h5.writeDoubles("checks/sensitivity/mass_flow_rate", rate, {rate.size()});
  h5.writeDoubles("checks/sensitivity/relative_change", change, {change.size()});
  h5.writeDoubles("checks/sensitivity/converged", converged, {converged.size()});
  h5.writeDoubles("checks/sensitivity/iteration_spread", spread, {spread.size()});
  h5.writeString("checks_sensitivity_rows", sensitivityToJson(rows, std::nan("")).dump());
}

nlohmann::json sensitivityToJson(const std::vector<continuum::SensitivityRow>& rows, double outlet) {
  nlohmann::json list = nlohmann::json::array();
  for (const continuum::SensitivityRow& r : rows) {
    list.push_back({{"parameter", r.parameter}, {"value", r.value}, {"mass_flow_rate", r.mass_flow_rate},
                    {"relative_change", r.relative_change}, {"iterations", r.iterations}, {"converged", r.converged},
                    {"iteration_spread", r.iteration_spread}});
    if (!r.failed.empty()) list.back()["failed"] = r.failed;
  }
  return {{"outlet", std::isfinite(outlet) ? nlohmann::json(outlet) : nlohmann::json(nullptr)}, {"rows", list}};
}

std::vector<std::pair<std::string, std::string>> sensitivityTexts(const std::vector<continuum::SensitivityRow>& rows,
                                                                  double outlet) {
  std::ostringstream dat, tex;
  dat << "# parameter value mass_flow_rate(x L) relative_change converged iteration_spread  (D_o = " << outlet << ")\n";
  tex << "\\begin{tabular}{llrrlr}\n\\toprule\nVaried & Setting & Discharge & Change & Converged & Spread \\\\\n\\midrule\n";
  for (const continuum::SensitivityRow& r : rows) {
    dat << r.parameter << " " << r.value << " " << continuumNumber(r.mass_flow_rate) << " "
        << continuumNumber(r.relative_change) << " " << (r.converged ? 1 : 0) << " "
        << continuumNumber(r.iteration_spread) << "\n";
    std::string parameter = r.parameter, value = r.value;
    for (std::string* text : {&parameter, &value})
      for (std::size_t k = text->find('_'); k != std::string::npos; k = text->find('_', k + 2)) text->replace(k, 1, "\\_");
    std::ostringstream rate, change, spread;
    rate << std::setprecision(4) << r.mass_flow_rate;
    change << std::showpos << std::fixed << std::setprecision(1) << 100.0 * r.relative_change << "\\%";
    if (r.converged) spread << "--";  // converged: known to the tolerance
    else spread << std::setprecision(2) << 100.0 * r.iteration_spread << "\\%";
    tex << parameter << " & " << value << " & " << rate.str() << " & " << change.str() << " & "
        << (!r.failed.empty() ? "\\textbf{failed}" : r.converged ? "yes" : "\\textbf{no}") << " & " << spread.str()
        << " \\\\\n";
  }
  tex << "\\bottomrule\n\\end{tabular}\n";
  return {{"_sensitivity.dat", dat.str()}, {"_sensitivity.tex", tex.str()}};
}

namespace {
double secondsNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

SolveProgress::SolveProgress(int total) : total_(total), started_(secondsNow()) {}

void SolveProgress::done(const std::string& what, const continuum::BinSolveOutcome& outcome) {
  const double now = secondsNow();
  ++count_;
  const double eta = (now - started_) / count_ * std::max(total_ - count_, 0);
  std::cerr << "continuum: [" << count_ << "/" << total_ << "] " << what << ": ";
  if (const auto& r = outcome.result) {
    std::cerr << "discharge " << formatNumber(r->mass_flow_rate, 5) << ", " << r->iterations << " iterations, "
              << (r->converged ? "converged" : "NOT converged");
  } else {
    std::cerr << "FAILED (" << outcome.error << ")";
  }
  std::cerr << ", " << formatNumber(outcome.seconds, 3) << " s; ETA " << formatNumber(eta / 60.0, 2) << " min\n";
}

}  // namespace io
