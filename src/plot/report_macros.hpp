// The report's macro file (STYLE: every number of the report is generated): \rep...
// for every reproduced number and fit (chi2/dof, verdict, range, se or bound),
// \pub... for every published value, the verify counts, the provenance and the
// model and protocol of each family; and the fit values as gnuplot variables for
// the figure keys.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "plot/model_parameters.hpp"
#include "plot/published_claims.hpp"
#include "plot/report_numbers.hpp"

namespace plot {

struct MacroInputs {
  ReportData data;
  std::vector<Claim> claims;
  std::string profile;
  std::vector<std::string> program_versions;   // distinct, in order
  std::string num_bin_runs, num_incline_runs;  // as the report prints them
  double bin_runs = 0.0, incline_runs = 0.0;   // members per case of each family
  std::vector<CaseParameters> bin_cases, incline_cases;
  nlohmann::json bin_transform_config = nlohmann::json::object();  // the ROI clearances
  std::size_t num_bin_cases = 0, num_incline_cases = 0;
};

struct MacroFiles {
  std::string latex, gnuplot;
};

MacroFiles reportMacros(const MacroInputs& in);

}  // namespace plot
