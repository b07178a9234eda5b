#include "continuum/sensitivity.hpp"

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

}  // namespace continuum
