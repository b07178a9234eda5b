// The report's tables as text and LaTeX: the verify table (every claim beside its
// reproduced number, DESIGN Sec. 7) and Table 1 (phi = phi_m - r I^s per system).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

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

}  // namespace plot
