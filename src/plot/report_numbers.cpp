#include "plot/report_numbers.hpp"

#include <algorithm>
#include <cmath>

#include "io/number_text.hpp"

namespace plot {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using nlohmann::json;
}  // namespace

RoiStats roiStats(const std::vector<CaseRoi>& cases, const PointFunction& f, double i_above, double i_at_most) {
  RoiStats s;
  double sum = 0.0;
  for (const CaseRoi& c : cases) {
    const std::vector<double>& is = c.mean.at("I");
    for (std::size_t k = 0; k < c.roi.size(); ++k) {
      if (c.roi[k] != 1) continue;
      const double i = is[k];
      if (!(i > i_above && i <= i_at_most)) continue;
      std::map<std::string, double> point;
      for (const auto& [q, values] : c.mean) point[q] = values[k];
      const double x = f(point);
      if (!std::isfinite(x)) continue;
      s.min = s.count ? std::min(s.min, x) : x;
      s.max = s.count ? std::max(s.max, x) : x;
      sum += x;
      ++s.count;
    }
  }
  if (s.count) s.mean = sum / static_cast<double>(s.count);
  return s;
}

ReproducedNumber fitParameter(const json& fits, const std::string& fit, const std::string& param) {
  auto child = [](const json& j, const std::string& key) {
    return j.is_object() && j.contains(key) ? j.at(key) : json(nullptr);
  };
  const json entry = child(child(child(child(fits, "fits"), fit), "params"), param);
  const json bound = child(entry, "at_bound");
  const json goodness = child(child(child(fits, "fits"), fit), "goodness");
  const json good = child(goodness, "good");
  const std::string quality =
      good.is_boolean() && !good.get<bool>() ? child(goodness, "verdict").get<std::string>() : std::string();
  const json unsteady = child(fits, "included_unsteady");
  return {io::numberOrNaN(child(entry, "value")), io::numberOrNaN(child(entry, "se")), kNaN, kNaN,
          bound.is_string() ? bound.get<std::string>() : std::string(), quality,
          unsteady.is_array() && !unsteady.empty()};
}

std::vector<std::string> binRoiQuantities() {
  return {"Re_G", "mu", "phi", "N1", "N2", "P_x", "P_y", "P_z", "u_x", "u_y", "u_z", "speed", "eta"};
}

std::vector<RoiMaximumKey> roiMaximumKeys() {
  return {{"bin.I_max", "bin", "I"}, {"bin.Re_G_max", "bin", "Re_G"}, {"incline.I_max", "incline", "I"}};
}

std::vector<RoiRangeKey> roiRangeKeys() {
  return {{"bin.mu_range_I_below_0.02", "mu", -1e300, 0.02}, {"bin.phi_range_I_at_most_0.03", "phi", -1e300, 0.03}};
}

std::map<std::string, ReproducedNumber> reproducedNumbers(const ReportData& data) {
  std::map<std::string, ReproducedNumber> r;
  for (const BinFlow& b : data.bin_flows) {
    const std::string d = io::formatNumber(b.outlet_width);
    r["mass_rate_D" + d] = {b.mass_rate, b.mass_rate_se, kNaN, kNaN};
    r["free_surface_D" + d] = {b.free_surface, kNaN, kNaN, kNaN};
  }
  for (const auto& [family, fits] :
       {std::pair<std::string, const json&>{"bin", data.fits_bin}, {"incline", data.fits_incline}}) {
    const json all = io::atPath(fits, "fits");
    if (!all.is_object()) continue;
    for (const auto& [name, fit] : all.items()) {
      const json params = io::atPath(fit, "params");
      if (!params.is_object()) continue;
      for (const auto& [p, value] : params.items()) r[family + "." + name + "." + p] = fitParameter(fits, name, p);
    }
    const json re = io::atPath(fits, "derived.reynolds");
    r[family + ".Re_max"] = {io::numberOrNaN(io::atPath(re, "max")), kNaN, io::numberOrNaN(io::atPath(re, "min")),
                             io::numberOrNaN(io::atPath(re, "max"))};
  }
  auto value = [](const std::string& q) { return [q](const std::map<std::string, double>& p) { return p.at(q); }; };
  auto ratio = [](const std::string& a, const std::string& b) {
    return [a, b](const std::map<std::string, double>& p) { return p.at(a) / p.at(b); };
  };
  auto spread = [](const RoiStats& s) { return ReproducedNumber{s.max, kNaN, s.min, s.max}; };
  auto range = [](const RoiStats& s) { return ReproducedNumber{kNaN, kNaN, s.min, s.max}; };
  auto average = [](const RoiStats& s) { return ReproducedNumber{s.mean, kNaN, s.min, s.max}; };
  const std::vector<CaseRoi>& bin = data.bin_roi;
  for (const RoiMaximumKey& k : roiMaximumKeys())
    r[k.key] = spread(roiStats(k.family == "bin" ? bin : data.incline_roi, value(k.quantity)));
  for (const RoiRangeKey& k : roiRangeKeys()) r[k.key] = range(roiStats(bin, value(k.quantity), k.i_above, k.i_at_most));
  r["bin.N1_mean"] = average(roiStats(bin, value("N1")));
  r["bin.N2_mean"] = average(roiStats(bin, value("N2")));
  r["bin.P_x_over_P_y_mean"] = average(roiStats(bin, ratio("P_x", "P_y")));
  r["bin.P_z_over_P_y_mean"] = average(roiStats(bin, ratio("P_z", "P_y")));
  r["bin.u_x_over_u_y_mean"] = average(roiStats(bin, ratio("u_x", "u_y")));
  r["bin.u_z_over_u_y_mean"] = average(roiStats(bin, ratio("u_z", "u_y")));
  return r;
}

}  // namespace plot
