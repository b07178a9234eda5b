#include "io/continuum_incline.hpp"

#include <sstream>

#include "continuum/inclined_flow.hpp"
#include "continuum/law_uncertainty.hpp"
#include "io/atomic_file.hpp"
#include "io/continuum_output.hpp"
#include "io/settings_reader.hpp"

namespace io {

namespace {
using nlohmann::json;

std::vector<double> anglesOf(const json& inc) { return inc.at("angles_deg").get<std::vector<double>>(); }

continuum::InclinedFlowSettings layerSettings(const json& inc) {
  continuum::InclinedFlowSettings is;
  is.layer_height = settings::requiredNumber(inc, "layer_height", "incline");
  is.samples = static_cast<int>(settings::requiredNumber(inc, "samples", "incline"));
  return is;
}
}  // namespace

json solveInclineLayers(const SystemLaw& law, const json& inc, const std::string& stem, H5Writer* h5,
                        std::vector<std::string>* written) {
  const std::string file = stem + "_incline_profiles.dat";
  const std::vector<double> angles = anglesOf(inc);
  continuum::InclinedFlowSettings is = layerSettings(inc);
  if (!law.law) {  // not solved: the file says why, the data stay empty
    h5->writeString("incline/undetermined", law.why);
    writeTextAtomically(file, "# incline not solved: " + law.why + "\n");
    written->push_back(file);
    return {{"solved", false}, {"why", law.why}};
  }
  const double settings_height = is.layer_height;
  std::vector<continuum::InclinedFlowProfile> profiles;
  std::vector<double> heights, surface_se;  // surface_se: the law's own error (delta method on the fits)
  json height_sources = json::array();
  for (double a : angles) {  // each angle's layer at the DEM's measured height
    is.angle_deg = a;
    std::string source;
    is.layer_height = measuredHeight(law, a, settings_height, &source);
    heights.push_back(is.layer_height);
    height_sources.push_back(source);
    profiles.push_back(continuum::solveInclinedFlow(*law.law, is));
    surface_se.push_back(continuum::propagatedStandardError(
        *law.law, law.covariance,
        [&](const continuum::ContinuumLaw& l) { return continuum::solveInclinedFlow(l, is).surface_velocity; }));
  }
  std::vector<double> vx, ys, inertial, ratio, phi, surface, rate;
  for (const auto& p : profiles) {
    vx.insert(vx.end(), p.velocity.begin(), p.velocity.end());
    ys.insert(ys.end(), p.height.begin(), p.height.end());
    inertial.push_back(p.inertial_number);
    ratio.push_back(p.normal_stress_ratio);
    phi.push_back(p.solid_fraction);
    surface.push_back(p.surface_velocity);
    rate.push_back(p.mass_flow_rate_per_width);
  }
  const Shape per_angle = {angles.size()}, profile = {angles.size(), profiles.front().height.size()};
  h5->writeDoubles("incline/angles_deg", angles, per_angle);
  h5->writeDoubles("incline/y", ys, profile);
  h5->writeDoubles("incline/layer_height", heights, per_angle);
  h5->writeDoubles("incline/v_x", vx, profile);
  h5->writeDoubles("incline/inertial_number", inertial, per_angle);
  h5->writeDoubles("incline/normal_stress_ratio", ratio, per_angle);
  h5->writeDoubles("incline/solid_fraction", phi, per_angle);
  h5->writeDoubles("incline/surface_velocity", surface, per_angle);
  h5->writeDoubles("incline/surface_velocity_law_se", surface_se, per_angle);
  h5->writeDoubles("incline/mass_flow_rate_per_width", rate, per_angle);
  writeTextAtomically(file, inclineProfilesText(angles, profiles, is.samples));
  written->push_back(file);
  return {{"angles_deg", angles}, {"layer_height", heights}, {"layer_height_source", height_sources},
          {"inertial_number", inertial}, {"normal_stress_ratio_P_y_by_P", ratio},
          {"surface_velocity", surface}, {"surface_velocity_law_se", surface_se}};
}

void solveInclineJop(const SystemLaw& law, const json& inc, H5Writer* h5, json* summary) {
  json& rows = (*summary)["incline"] = json::array();
  if (!law.law) {
    h5->writeString("incline_jop/undetermined", law.why);
    (*summary)["incline_why"] = law.why;
    return;
  }
  continuum::InclinedFlowSettings is = layerSettings(inc);
  const double settings_height = is.layer_height;
  for (double a : anglesOf(inc)) {
    std::string source;
    is.angle_deg = a;
    is.layer_height = measuredHeight(law, a, settings_height, &source);
    json row = {{"angle_deg", a}};
    try {
      const continuum::InclinedFlowProfile p = continuum::solveInclinedFlow(*law.law, is);
      std::ostringstream group;
      group << "incline_jop/A" << a << "/";
      h5->writeDoubles(group.str() + "y", p.height, {p.height.size()});
      h5->writeDoubles(group.str() + "v_x", p.velocity, {p.velocity.size()});
      row["surface_velocity"] = p.surface_velocity;
      row["inertial_number"] = p.inertial_number;
    } catch (const std::exception& e) {  // tan(theta) outside (mu_s, mu_m): no steady flow
      row["failed"] = e.what();
    }
    rows.push_back(row);
  }
}

}  // namespace io
