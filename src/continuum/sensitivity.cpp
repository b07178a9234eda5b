#include "continuum/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace continuum {

std::string toString(BaseFriction base) {
  switch (base) {
    case BaseFriction::kNoSlip: return "no_slip";
    case BaseFriction::kFreeSlip: return "free_slip";
    case BaseFriction::kCoulomb: return "coulomb";
  }
  return "";
}

namespace {
std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}
}  // namespace

std::vector<SensitivityVariant> sensitivityVariants(const BinFlowSettings& reference,
                                                    const std::vector<double>& grid_spacings,
                                                    const std::vector<double>& regularisation_factors,
                                                    const std::vector<double>& pressure_floor_factors,
                                                    const std::vector<BaseFriction>& bases) {
  std::vector<SensitivityVariant> v = {{"reference", toString(reference.base), reference}};
  for (double h : grid_spacings) {
    if (h == reference.grid_spacing) continue;
    SensitivityVariant x{"grid_spacing", number(h), reference};
    x.settings.grid_spacing = h;
    v.push_back(x);
  }
  for (double f : regularisation_factors) {
    SensitivityVariant x{"regularisation_shear_rate", "x" + number(f), reference};
    x.settings.regularisation_shear_rate *= f;
    v.push_back(x);
  }
  for (double f : pressure_floor_factors) {
    SensitivityVariant x{"pressure_floor", "x" + number(f), reference};
    x.settings.pressure_floor *= f;
    v.push_back(x);
  }
  for (BaseFriction b : bases) {
    if (b == reference.base) continue;
    SensitivityVariant x{"base", toString(b), reference};
    x.settings.base = b;
    v.push_back(x);
  }
  return v;
}

std::vector<SensitivityRow> sensitivityRows(const std::vector<SensitivityVariant>& variants,
                                            const std::vector<const BinSolveOutcome*>& outcomes) {
  if (outcomes.size() != variants.size()) {
    throw std::invalid_argument("sensitivity: " + std::to_string(outcomes.size()) + " outcomes for " +
                                std::to_string(variants.size()) + " variants");
  }
  std::vector<SensitivityRow> rows;
  for (std::size_t k = 0; k < variants.size(); ++k) {
    SensitivityRow row{variants[k].parameter, variants[k].value, std::nan(""), 0.0, 0, false, std::nan(""), ""};
    if (const auto& r = outcomes[k]->result) {
      row.mass_flow_rate = r->mass_flow_rate;
      row.iterations = r->iterations;
      row.converged = r->converged;
      row.iteration_spread = r->iteration_spread;
    } else {
      row.failed = outcomes[k]->error;
    }
    rows.push_back(row);
  }
  for (SensitivityRow& row : rows) row.relative_change = row.mass_flow_rate / rows.front().mass_flow_rate - 1.0;
  return rows;
}

std::vector<SensitivityRow> gridLimitRows(const std::vector<SensitivityVariant>& variants,
                                          const std::vector<SensitivityRow>& rows) {
  if (rows.size() != variants.size() || rows.empty()) {
    throw std::invalid_argument("gridLimitRows: " + std::to_string(rows.size()) + " rows for " +
                                std::to_string(variants.size()) + " variants");
  }
  std::vector<std::pair<double, double>> grids;  // (h, Q), coarsest first
  for (std::size_t k = 0; k < rows.size(); ++k)
    if ((k == 0 || rows[k].parameter == "grid_spacing") && rows[k].converged && std::isfinite(rows[k].mass_flow_rate))
      grids.push_back({variants[k].settings.grid_spacing, rows[k].mass_flow_rate});
  std::sort(grids.begin(), grids.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<SensitivityRow> out;
  const double reference = rows.front().mass_flow_rate;
  auto limit = [&](const std::string& value, double q0) {
    out.push_back(SensitivityRow{"grid_limit", value, q0, q0 / reference - 1.0, 0, std::isfinite(q0), 0.0, ""});
  };
  const std::size_t n = grids.size();
  if (n < 2) return out;
  if (n == 2) {
    const auto [h_c, q_c] = grids[0];
    const auto [h_f, q_f] = grids[1];
    const double r = h_c / h_f;
    limit("Richardson p = 1", q_f + (q_f - q_c) / (r - 1.0));
    limit("Richardson p = 2", q_f + (q_f - q_c) / (r * r - 1.0));
    return out;
  }
  const auto [h_c, q_c] = grids[n - 3];
  const auto [h_m, q_m] = grids[n - 2];
  const auto [h_f, q_f] = grids[n - 1];
  const double r = h_c / h_m, ratio = (q_c - q_m) / (q_m - q_f);
  if (std::fabs(h_m / h_f - r) > 1e-9 * r) {
    limit("grids not at one ratio", std::nan(""));
    return out;
  }
  if (!(ratio > 1.0)) {
    limit("not monotone", std::nan(""));
    return out;
  }
  const double p = std::log(ratio) / std::log(r);
  limit("Richardson, observed p = " + number(std::round(100.0 * p) / 100.0), q_f + (q_f - q_m) / (std::pow(r, p) - 1.0));
  return out;
}

}  // namespace continuum
