// The continuum solution (the `continuum` stage) beside the DEM it models: mass
// rates, v_y at the outlet and on the centreline, |v| maps on the DEM grid and
// streamlines per outlet, and the incline v_x profiles (doc/DESIGN.md Sec. 10). A system
// the continuum stage did not solve gets files that say why.
#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace plot {

struct ContinuumCompareInputs {
  std::string continuum;  // CONTINUUM.h5 or its manifest
  std::vector<std::string> bin_fields, bin_rheology, incline_rheology;  // one pair per bin case
  std::string incline_fits;  // the incline's fits.json or its manifest (optional): the law's miss per angle
  nlohmann::json published = nlohmann::json::object();
  std::size_t seeds = 15;  // streamline seeds per outlet
};

struct ContinuumComparison {
  std::vector<std::pair<std::string, std::string>> files;  // file name -> text, in order
  std::string summary, macros;
  // the comparison's numbers by key (continuum.mass_rate_ratio_D<D>,
  // continuum.bulk_max_rel_diff_A<theta>; NaN where not measured), for the targets table
  std::map<std::string, double> numbers;
};

ContinuumComparison compareContinuum(const ContinuumCompareInputs& in);

}  // namespace plot
