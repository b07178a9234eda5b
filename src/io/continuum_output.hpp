// The continuum stage's results as HDF5 groups and gnuplot-ready text: the inclined
// profiles v_x(y) per angle, and per outlet the bin's fields, outlet and centreline.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "continuum/bin_flow.hpp"
#include "continuum/inclined_flow.hpp"
#include "continuum/sensitivity.hpp"
#include "continuum/solve_batch.hpp"
#include "io/h5_file.hpp"

#include "io/number_text.hpp"

namespace io {

// One gnuplot index per angle: "# theta = ..., H = ..." then rows y v_x(y).
std::string inclineProfilesText(const std::vector<double>& angles,
                                const std::vector<continuum::InclinedFlowProfile>& profiles, int samples);
// One outlet's solution under `group` ("bin/D8/"): grid, fields, outlet, rates, Picard.
void writeBinSolution(H5Writer& h5, const std::string& group, const continuum::BinFlowResult& r);
// {"_field.dat", ...}, {"_outlet.dat", ...}, {"_centreline.dat", ...} of one outlet.
std::vector<std::pair<std::string, std::string>> binSolutionTexts(const continuum::BinFlowResult& r, double outlet);
// The sensitivity table: checks/sensitivity_* in the HDF5 file; {"_sensitivity.dat", text},
// {"_sensitivity.tex", a LaTeX tabular}; and as JSON for the manifest.
void writeSensitivity(H5Writer& h5, const std::vector<continuum::SensitivityRow>& rows);
std::vector<std::pair<std::string, std::string>> sensitivityTexts(const std::vector<continuum::SensitivityRow>& rows,
                                                                  double outlet);
nlohmann::json sensitivityToJson(const std::vector<continuum::SensitivityRow>& rows, double outlet);
// A line on stderr per bin solve, which take minutes: "[k/N] what: discharge, iterations,
// converged, the solve's own seconds; ETA" (from the wall time per solve so far).
class SolveProgress {
 public:
  explicit SolveProgress(int total);
  void done(const std::string& what, const continuum::BinSolveOutcome& outcome);
 private:
  int total_, count_ = 0;
  double started_;
};
// 10 significant digits ("NaN" when not finite), as every continuum text file writes numbers.
inline std::string continuumNumber(double x) { return formatNumber(x, 10); }
double binSpeed(const continuum::BinFlowResult& r, std::size_t k);  // |v| of cell k

}  // namespace io
