#include "plot/report_inputs.hpp"

#include <stdexcept>

#include "io/number_text.hpp"
#include "io/stage_inputs.hpp"

namespace plot {

using nlohmann::json;

double caseControl(const io::H5Reader& in) {
  const json config = json::parse(in.readString("config"));
  if (in.readString("system") == "bin") return config.at("bin").at("outlet_width").get<double>();
  return config.at("incline").at("angle_deg").get<double>();
}

CaseRoi readCaseRoi(const std::string& input, const std::vector<std::string>& quantities) {
  const std::string path = io::resolveH5(input);
  const io::H5Reader in(path);
  CaseRoi c;
  c.roi = in.readInts("roi");
  for (const std::string& q : quantities) {
    if (!in.has("mean/" + q)) throw std::runtime_error(path + " has no dataset mean/" + q);
    c.mean[q] = in.readDoubles("mean/" + q);
  }
  c.mean["I"] = in.readDoubles("mean/I");
  for (const auto& [q, values] : c.mean)
    if (in.has("stderr/" + q)) c.se[q] = in.readDoubles("stderr/" + q);
  const std::vector<double> xs = in.readDoubles("grid/x"), ys = in.readDoubles("grid/y");
  if (xs.size() * ys.size() != c.roi.size())
    throw std::runtime_error(path + ": roi has " + std::to_string(c.roi.size()) + " points, the grid " +
                             std::to_string(xs.size()) + " x " + std::to_string(ys.size()));
  for (std::size_t k = 0; k < c.roi.size(); ++k) {  // [ny, nx] row-major
    c.x.push_back(xs[k % xs.size()]);
    c.y.push_back(ys[k / xs.size()]);
  }
  if (in.hasString("config")) c.control = caseControl(in);
  return c;
}

ReportData readReportData(const ReportInputs& in) {
  if (in.bin_fields.empty() || in.bin_rheology.empty() || in.incline_rheology.empty())
    throw std::runtime_error("give --bin-fields, --bin-rheology and --incline-rheology (at least one each)");
  ReportData d;
  for (const std::string& input : in.bin_fields) {
    const io::H5Reader f(io::resolveH5(input));
    d.bin_flows.push_back({caseControl(f), f.readScalar("flow/mass_rate_mean"), f.readScalar("flow/mass_rate_stderr"),
                           f.readScalar("flow/free_surface_mean")});
  }
  d.fits_bin = io::readJsonFile(io::resolveJson(in.fits_bin));
  d.fits_incline = io::readJsonFile(io::resolveJson(in.fits_incline));
  for (const std::string& input : in.bin_rheology) d.bin_roi.push_back(readCaseRoi(input, binRoiQuantities()));
  for (const std::string& input : in.incline_rheology) d.incline_roi.push_back(readCaseRoi(input, {}));
  return d;
}

CaseParameters readCaseParameters(const std::string& input) {
  const std::string path = io::resolveH5(input);
  const io::H5Reader f(path);
  if (!f.hasString("config")) throw std::runtime_error(path + " records no config");
  json c;
  try {
    c = json::parse(f.readString("config"));
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": config is not valid JSON (" + e.what() + ")");
  }
  auto number = [&](const char* dotted) { return io::numberOrNaN(io::atPath(c, dotted)); };
  CaseParameters p;
  p.particle_count = number("particles.count");
  p.diameter_min = number("particles.diameter_min");
  p.diameter_max = number("particles.diameter_max");
  p.density = number("particles.density");
  p.stiffness = number("contact.stiffness");
  p.restitution = number("contact.restitution");
  p.friction = number("contact.friction");
  const json damping = io::atPath(c, "contact.damping_model");
  if (damping.is_string()) p.damping_model = damping.get<std::string>();
  p.dt = number("run.dt");
  p.steps = number("run.steps");
  p.sample_start_time = number("run.sample_start_time");
  p.sample_interval_steps = number("run.sample_interval_steps");
  p.coarse_grain_width = number("coarse_grain.width");
  p.steady_window = number("steady.window");
  p.max_drift_rate = number("steady.max_drift_rate");
  p.steady_significance = number("steady.significance");
  p.max_remaining = number("steady.max_remaining");
  p.remaining_significance = number("steady.remaining_significance");
  p.extrapolate_at = number("steady.extrapolate_at");
  p.bin_width = number("bin.width");
  p.bin_thickness = number("bin.thickness");
  p.outlet_width = number("bin.outlet_width");
  p.reinsert_min_height = number("bin.reinsert_min_height");
  p.reinsert_max_height = number("bin.reinsert_max_height");
  p.incline_length = number("incline.length");
  p.incline_width = number("incline.width");
  p.angle_deg = number("incline.angle_deg");
  p.base_thickness = number("incline.base_thickness");
  return p;
}

std::vector<std::string> inputManifests(const ReportInputs& in) {
  std::vector<std::string> manifests;
  for (const auto* list : {&in.bin_fields, &in.incline_fields, &in.bin_rheology, &in.incline_rheology})
    for (const std::string& p : *list)
      if (io::endsWith(p, ".manifest.json")) manifests.push_back(p);
  for (const std::string* p : {&in.fits_bin, &in.fits_incline})
    if (io::endsWith(*p, ".manifest.json")) manifests.push_back(*p);
  return manifests;
}

}  // namespace plot
