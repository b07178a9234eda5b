// The report's tables as text and LaTeX: the verify table (every claim beside its
// reproduced number, doc/DESIGN.md Sec. 7), Table 1 (phi = phi_m - r I^s per system) and the
// incline's correlations under the two protocols.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "plot/deviation_diagnosis.hpp"
#include "plot/published_claims.hpp"

namespace plot {

struct TextAndLatex {
  std::string text, latex;
};

// One row per claim with published, reproduced, tolerance and status; the text ends
// with the counts (within tolerance, deviations, missing, from poor fits).
TextAndLatex verifyTable(const std::vector<Comparison>& rows, const std::string& profile,
                         const std::string& against = "published (Bhateja & Khakhar)");

// Table 1: the incline's phi fit and the bin's low- and high-I fits, value +- se (or
// the bound a parameter is held on) beside the published value of each.
TextAndLatex phiTable(const nlohmann::json& fits_bin, const nlohmann::json& fits_incline,
                      const std::vector<Claim>& claims);

// The incline's correlations from its steady state beside those from the paper's
// protocol (PROTOCOL=literal: members from rest, sampled from t = 50), each value +- se
// with its fit's chi2/dof, and the published value (doc/DESIGN.md Sec. 9). Either is null when that
// protocol was not run; a column whose fit used cases not steady says how many.
TextAndLatex protocolTable(const nlohmann::json& steady, const nlohmann::json& literal,
                           const std::vector<Claim>& claims);

// What each deviation is due to (plot/deviation_diagnosis): claim, measurement, cause.
TextAndLatex deviationTable(const std::vector<DeviationDiagnosis>& rows, const std::string& profile);

}  // namespace plot
