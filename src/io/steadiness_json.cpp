#include "io/steadiness_json.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace io {

namespace {

// The series' remaining approach (cg/approach.hpp) and whether it is close enough.
nlohmann::json approachJson(const cg::SeriesVerdict& s) {
  if (!s.approach_undetermined.empty())
    return {{"undetermined", s.approach_undetermined}, {"close_enough", s.close_enough}};
  const cg::ApproachEstimate& a = s.approach;
  return {{"remaining", a.remaining},       {"remaining_se", a.remaining_se}, {"asymptote", a.asymptote},
          {"remaining_upper", a.remaining_upper}, {"relaxation_time", a.relaxation_time},
          {"unbounded", a.unbounded},       {"span", {a.t_start, a.t_end}},
          {"close_enough", s.close_enough}};
}

}  // namespace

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
    series[s.name]["approach"] = approachJson(s);
  }
  return {{"steady", v.steady},
          {"window", {v.t_start, v.t_end}},
          {"criterion", {{"max_drift_rate", c.max_drift_rate}, {"significance", c.significance},
                         {"max_remaining", c.max_remaining}, {"remaining_significance", c.remaining_significance},
                         {"approach_windows", c.approach_windows},
                         {"rule", c.max_remaining > 0.0
                                      ? "|drift_rate| <= max_drift_rate + significance * drift_rate_se and "
                                        "remaining <= max_remaining + remaining_significance * remaining_se"
                                      : "|drift_rate| <= max_drift_rate + significance * drift_rate_se"}}},
          {"series", series}};
}

nlohmann::json toJson(const cg::EnsembleVerdict& v, const dem::SteadyConfig& c) {
  nlohmann::json series = nlohmann::json::object();
  for (const cg::EnsembleSeriesVerdict& s : v.series) {
    if (!s.undetermined.empty()) {
      series[s.name] = {{"steady", false}, {"undetermined", s.undetermined}};
      continue;
    }
    series[s.name] = {{"mean_drift_rate", s.mean_rate},
                      {"mean_drift_rate_se", s.standard_error},
                      {"members", s.members},
                      {"steady", s.steady}};
  }
  return {{"steady", v.steady},
          {"criterion", {{"max_drift_rate", c.max_drift_rate}, {"significance", c.significance},
                         {"rule", "|mean member drift_rate| <= max_drift_rate + significance * its se "
                                  "(the members' scatter / sqrt(members))"}}},
          {"series", series}};
}

bool isSteadyRun(const Manifest& m, const std::string& path) {
  if (!m.extra.contains("steadiness") || !m.extra["steadiness"].contains("steady"))
    throw std::runtime_error(path + " has no extra.steadiness verdict (made by an older simulate?): rerun it");
  return m.extra["steadiness"]["steady"].get<bool>();
}

MemberSteadiness readMemberSteadiness(const Manifest& m, const std::string& path) {
  const bool steady = isSteadyRun(m, path);
  const nlohmann::json& v = m.extra["steadiness"];
  MemberSteadiness s;
  const bool branched = v.contains("spin_up_steady");
  s.admitted = branched ? v["spin_up_steady"].get<bool>() : steady;
  s.own_window_steady = v.value("own_window_steady", steady);
  const nlohmann::json series = v.value("series", nlohmann::json::object());
  for (const auto& [name, entry] : series.items())
    s.drifts.push_back({name, entry.contains("drift_rate") ? entry["drift_rate"].get<double>() : std::nan("")});
  auto overWindow = [&](const char* name) {
    return series.contains(name) && series[name].contains("drift_over_window")
               ? series[name]["drift_over_window"].get<double>()
               : std::nan("");
  };
  s.kinetic_energy_drift = overWindow("kinetic_energy");
  s.mean_speed_drift = overWindow("mean_speed");
  if (v.contains("criterion")) {
    s.criterion.max_drift_rate = v["criterion"].value("max_drift_rate", s.criterion.max_drift_rate);
    s.criterion.significance = v["criterion"].value("significance", s.criterion.significance);
  } else if (m.config.contains("steady")) {
    s.criterion.max_drift_rate = m.config["steady"].value("max_drift_rate", s.criterion.max_drift_rate);
    s.criterion.significance = m.config["steady"].value("significance", s.criterion.significance);
  }
  return s;
}

nlohmann::json spinUpJson(const cg::SpinUpMonitor& monitor, const cg::RunVerdict& verdict,
                          const dem::SteadyConfig& criterion, double cap_time) {
  nlohmann::json j = toJson(verdict, criterion);
  j["steady"] = monitor.steady();
  j["steady_time"] = monitor.steady() ? nlohmann::json(monitor.steadyTime()) : nlohmann::json(nullptr);
  j["cap_time"] = cap_time;
  j["extrapolated"] = monitor.extrapolationTime() < 0.0
                          ? nlohmann::json(nullptr)
                          : nlohmann::json{{"time", monitor.extrapolationTime()},
                                           {"flow_scale", monitor.extrapolationFactor()}};
  return j;
}

std::string spinUpSummary(const cg::RunVerdict& verdict, double steady_time, double now) {
  std::ostringstream line;
  const bool steady = steady_time >= 0.0;
  line << std::setprecision(4) << "spin-up " << (steady ? "steady at t = " : "NOT steady by the cap, t = ")
       << (steady ? steady_time : now)
       << "; over t = " << verdict.t_start << "-" << verdict.t_end << ":";
  for (const cg::SeriesVerdict& v : verdict.series) {
    line << " " << v.name;
    if (!v.undetermined.empty()) {
      line << " undetermined (" << v.undetermined << ")";
      continue;
    }
    line << " " << v.drift.mean << " (drift " << std::showpos << std::setprecision(2) << 100.0 * 100.0 * v.drift.rate
         << std::noshowpos << " %/100";
    if (v.approach_undetermined.empty())
      line << ", " << 100.0 * v.approach.remaining << " +- " << 100.0 * v.approach.remaining_se << " % to go"
           << (v.close_enough ? "" : " (too far)");
    line << ")" << std::setprecision(4);
  }
  return line.str();
}

}  // namespace io
