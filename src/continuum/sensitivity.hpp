// How much the bin's discharge depends on what the model leaves to the solver (doc/DESIGN.md Sec. 10):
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

// Richardson's estimate of the discharge as dx -> 0, from the converged solves of the
// grid rows (the reference and each "grid_spacing" row of `rows`, whose spacings are the
// variants'), as rows "grid_limit" relative to the reference:
//  - three grids or more, the finest three h_c > h_m > h_f at one ratio r: the observed
//    order p = ln((Q_c - Q_m) / (Q_m - Q_f)) / ln r and Q_0 = Q_f + (Q_f - Q_m) / (r^p - 1);
//  - two grids: Q_0 for p = 1 and for p = 2, which bracket the limit of a monotone
//    convergence of order 1 to 2 (two grids cannot tell the order).
// No row when fewer than two grids converged; one of discharge NaN when three are not at
// one ratio or do not converge monotonically (value "not monotone").
std::vector<SensitivityRow> gridLimitRows(const std::vector<SensitivityVariant>& variants,
                                          const std::vector<SensitivityRow>& rows);

}  // namespace continuum
