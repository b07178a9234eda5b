#include "io/steadiness_json.hpp"

#include <stdexcept>

namespace io {

nlohmann::json toJson(const cg::RunVerdict& v, const dem::SteadyConfig& c) {
  nlohmann::json series = nlohmann::json::object();
  for (const cg::SeriesVerdict& s : v.series) {
    if (!s.undetermined.empty()) {
      series[s.name] = {{"steady", false}, {"undetermined", s.undetermined}};
      continue;
    }
    series[s.name] = {{"drift_rate", s.drift.rate},
                      {"drift_rate_se", s.drift.standard_error},
                      {"drift_over_window", s.drift.rate * (v.t_end - v.t_start)},
                      {"mean", s.drift.mean},
                      {"records", s.drift.samples},
                      {"correlation_time", s.correlation_time},
                      {"steady", s.steady}};
  }
  return {{"steady", v.steady},
          {"window", {v.t_start, v.t_end}},
          {"criterion", {{"max_drift_rate", c.max_drift_rate}, {"significance", c.significance},
                         {"rule", "|drift_rate| <= max_drift_rate + significance * drift_rate_se"}}},
          {"series", series}};
}

bool isSteadyRun(const Manifest& m, const std::string& path) {
  if (!m.extra.contains("steadiness") || !m.extra["steadiness"].contains("steady"))
    throw std::runtime_error(path + " has no extra.steadiness verdict (made by an older simulate?): rerun it");
  return m.extra["steadiness"]["steady"].get<bool>();
}

}  // namespace io
