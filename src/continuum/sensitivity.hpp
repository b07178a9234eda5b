// How much the bin's discharge depends on what the model leaves to the solver (issue 23):
// the grid spacing, the regularisation gdot_0 and the pressure floor, each scaled, and the
// base condition, each varied alone from the reference settings of one outlet.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "continuum/bin_flow.hpp"
#include "continuum/solve_batch.hpp"

namespace continuum {

struct SensitivityVariant {
  std::string parameter;  // "reference", "grid_spacing", "regularisation_shear_rate", "pressure_floor", "base"
  std::string value;      // as the table prints it ("0.25", "x0.5", "free_slip")
  BinFlowSettings settings;
};

struct SensitivityRow {
  std::string parameter, value;
  double mass_flow_rate = 0.0;
  double relative_change = 0.0;  // against the reference
  int iterations = 0;
  bool converged = false;
  double iteration_spread = 0.0;  // BinFlowResult::iteration_spread
  std::string failed;  // what the solver threw, when it did (discharge NaN)
};

std::string toString(BaseFriction base);  // "no_slip", "free_slip", "coulomb"

// The reference first, then one variant per spacing (other than the reference's), per
// factor of gdot_0 and of P_floor, and per base other than the reference's.
std::vector<SensitivityVariant> sensitivityVariants(const BinFlowSettings& reference,
                                                    const std::vector<double>& grid_spacings,
                                                    const std::vector<double>& regularisation_factors,
                                                    const std::vector<double>& pressure_floor_factors,
                                                    const std::vector<BaseFriction>& bases);

// The table from each variant's outcome (outcomes[k] of variants[k]; the first row is the
// reference every change is relative to).
std::vector<SensitivityRow> sensitivityRows(const std::vector<SensitivityVariant>& variants,
                                            const std::vector<const BinSolveOutcome*>& outcomes);

}  // namespace continuum
