// The continuum stage's inclined layers: each angle's fully developed profile with the
// system's own law at the DEM's measured layer height, written to the HDF5 file and to
// gnuplot-ready text, or the reason it was not solved.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/continuum_laws.hpp"
#include "io/h5_file.hpp"

namespace io {

// incline/... in `h5` and <stem>_incline_profiles.dat (added to `written`); v_s's error
// from the law's own covariance. Returns the manifest's summary ({"solved": false, "why"}
// when the law is missing).
nlohmann::json solveInclineLayers(const SystemLaw& law, const nlohmann::json& incline_settings, const std::string& stem,
                                  H5Writer* h5, std::vector<std::string>* written);
// The alternative (Jop) law's layers under incline_jop/A<theta>/ (y, v_x); in `summary`,
// "incline" holds a row per angle ("failed" where tan(theta) admits no steady flow) and
// "incline_why" why the law is missing.
void solveInclineJop(const SystemLaw& law, const nlohmann::json& incline_settings, H5Writer* h5, nlohmann::json* summary);

}  // namespace io
