#include "io/config_json.hpp"

#include <set>

#include "io/atomic_file.hpp"
#include "io/settings_reader.hpp"

namespace io {
namespace {

using dem::ConfigError;
using nlohmann::json;

// Reads the keys of one JSON object, remembering which were used, so that any key
// left over at the end is reported as unknown.
class ObjectReader {
 public:
  ObjectReader(const json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) throw ConfigError(where() + " must be a JSON object");
  }
  bool has(const std::string& key) const { return j_.contains(key); }
  const json& at(const std::string& key) {
    used_.insert(key);
    if (!j_.contains(key)) throw ConfigError("missing key " + name(key));
    return j_.at(key);
  }
  double number(const std::string& key) {
    const json& v = at(key);
    if (!v.is_number()) throw ConfigError(name(key) + " = " + v.dump() + " must be a number");
    return v.get<double>();
  }
  long integer(const std::string& key) {
    const json& v = at(key);
    if (!v.is_number_integer()) throw ConfigError(name(key) + " = " + v.dump() + " must be an integer");
    return v.get<long>();
  }
  std::string text(const std::string& key, const std::set<std::string>& allowed) {
    const json& v = at(key);
    if (!v.is_string()) throw ConfigError(name(key) + " = " + v.dump() + " must be a string");
    const std::string s = v.get<std::string>();
    if (!allowed.count(s)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw ConfigError(name(key) + " = \"" + s + "\" is not allowed: one of " + list);
    }
    return s;
  }
  ObjectReader object(const std::string& key) { return ObjectReader(at(key), name(key)); }
  void finish() const {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (!used_.count(it.key()) && it.key().rfind("_doc", 0) != 0)
        throw ConfigError("unknown key " + name(it.key()));
  }

 private:
  std::string name(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  std::string where() const { return path_.empty() ? "the config" : path_; }
  const json& j_;
  std::string path_;
  std::set<std::string> used_;
};

}  // namespace

dem::SimulationConfig simulationConfigFromJson(const json& j) {
  dem::SimulationConfig c;
  ObjectReader root(j, "");
  c.system = root.text("system", {"bin", "incline"}) == "bin" ? dem::SystemKind::Bin : dem::SystemKind::Incline;
  {
    ObjectReader p = root.object("particles");
    c.particles.count = static_cast<int>(p.integer("count"));
    c.particles.diameter_min = p.number("diameter_min");
    c.particles.diameter_max = p.number("diameter_max");
    c.particles.density = p.number("density");
    p.finish();
  }
  {
    ObjectReader k = root.object("contact");
    c.contact.stiffness = k.number("stiffness");
    c.contact.restitution = k.number("restitution");
    c.contact.friction = k.number("friction");
    c.contact.tangential_damping_ratio = k.number("tangential_damping_ratio");
    c.contact.damping_model = k.text("damping_model", {"per_pair", "mean_pair"}) == "per_pair"
                                  ? dem::DampingModel::PerPair
                                  : dem::DampingModel::MeanPair;
    k.finish();
  }
  if (c.system == dem::SystemKind::Bin) {
    ObjectReader b = root.object("bin");
    c.bin.width = b.number("width");
    c.bin.thickness = b.number("thickness");
    c.bin.outlet_width = b.number("outlet_width");
    c.bin.reinsert_min_height = b.number("reinsert_min_height");
    c.bin.reinsert_max_height = b.number("reinsert_max_height");
    c.bin.exit_depth = b.number("exit_depth");
    b.finish();
  } else {
    ObjectReader in = root.object("incline");
    c.incline.length = in.number("length");
    c.incline.width = in.number("width");
    c.incline.angle_deg = in.number("angle_deg");
    c.incline.base_thickness = in.number("base_thickness");
    const long base_seed = in.integer("base_seed");
    if (base_seed < 0) throw ConfigError("incline.base_seed = " + std::to_string(base_seed) + " must be >= 0");
    c.incline.base_seed = static_cast<std::uint64_t>(base_seed);
    in.finish();
  }
  {
    ObjectReader r = root.object("run");
    c.run.dt = r.number("dt");
    c.run.steps = r.integer("steps");
    c.run.gravity = r.number("gravity");
    c.run.skin = r.number("skin");
    c.run.fill_spacing = r.number("fill_spacing");
    c.run.sample_start_time = r.number("sample_start_time");
    c.run.sample_interval_steps = static_cast<int>(r.integer("sample_interval_steps"));
    c.run.timeseries_interval_steps = static_cast<int>(r.integer("timeseries_interval_steps"));
    c.run.frame_interval_steps = static_cast<int>(r.integer("frame_interval_steps"));
    c.run.branch_velocity_noise = r.number("branch_velocity_noise");
    r.finish();
  }
  {
    ObjectReader s = root.object("steady");
    c.steady.window = s.number("window");
    c.steady.max_drift_rate = s.number("max_drift_rate");
    c.steady.significance = s.number("significance");
    c.steady.check_interval = s.number("check_interval");
    c.steady.max_remaining = s.number("max_remaining");
    // stated where the gap is judged (max_remaining > 0), optional where it is not
    if (c.steady.max_remaining > 0.0 || s.has("remaining_significance"))
      c.steady.remaining_significance = s.number("remaining_significance");
    c.steady.approach_windows = s.number("approach_windows");
    c.steady.extrapolate_at = s.number("extrapolate_at");
    s.finish();
  }
  {
    ObjectReader g = root.object("coarse_grain");
    c.coarse_grain.width = g.number("width");
    c.coarse_grain.spacing = g.number("spacing");
    c.coarse_grain.y_max = g.number("y_max");
    c.coarse_grain.profile_bin = g.number("profile_bin");
    g.finish();
  }
  root.finish();
  dem::validate(c);
  return c;
}

json toJson(const dem::SimulationConfig& c) {
  json j;
  j["system"] = c.system == dem::SystemKind::Bin ? "bin" : "incline";
  j["particles"] = {{"count", c.particles.count},
                    {"diameter_min", c.particles.diameter_min},
                    {"diameter_max", c.particles.diameter_max},
                    {"density", c.particles.density}};
  j["contact"] = {{"stiffness", c.contact.stiffness},
                  {"restitution", c.contact.restitution},
                  {"friction", c.contact.friction},
                  {"tangential_damping_ratio", c.contact.tangential_damping_ratio},
                  {"damping_model", c.contact.damping_model == dem::DampingModel::PerPair ? "per_pair" : "mean_pair"}};
  if (c.system == dem::SystemKind::Bin) {
    j["bin"] = {{"width", c.bin.width},
                {"thickness", c.bin.thickness},
                {"outlet_width", c.bin.outlet_width},
                {"reinsert_min_height", c.bin.reinsert_min_height},
                {"reinsert_max_height", c.bin.reinsert_max_height},
                {"exit_depth", c.bin.exit_depth}};
  } else {
    j["incline"] = {{"length", c.incline.length},
                    {"width", c.incline.width},
                    {"angle_deg", c.incline.angle_deg},
                    {"base_thickness", c.incline.base_thickness},
                    {"base_seed", c.incline.base_seed}};
  }
  j["run"] = {{"dt", c.run.dt},
              {"steps", c.run.steps},
              {"gravity", c.run.gravity},
              {"skin", c.run.skin},
              {"fill_spacing", c.run.fill_spacing},
              {"sample_start_time", c.run.sample_start_time},
              {"sample_interval_steps", c.run.sample_interval_steps},
              {"timeseries_interval_steps", c.run.timeseries_interval_steps},
              {"frame_interval_steps", c.run.frame_interval_steps},
              {"branch_velocity_noise", c.run.branch_velocity_noise}};
  j["steady"] = {{"window", c.steady.window},
                 {"max_drift_rate", c.steady.max_drift_rate},
                 {"significance", c.steady.significance},
                 {"check_interval", c.steady.check_interval},
                 {"max_remaining", c.steady.max_remaining},
                 {"remaining_significance", c.steady.remaining_significance},
                 {"approach_windows", c.steady.approach_windows},
                 {"extrapolate_at", c.steady.extrapolate_at}};
  j["coarse_grain"] = {{"width", c.coarse_grain.width},
                       {"spacing", c.coarse_grain.spacing},
                       {"y_max", c.coarse_grain.y_max},
                       {"profile_bin", c.coarse_grain.profile_bin}};
  return j;
}

json loadConfigJson(const std::string& path) {
  try {
    return json::parse(readText(path));
  } catch (const json::parse_error& e) {
    throw ConfigError("config " + path + " is not valid JSON: " + e.what());
  } catch (const std::runtime_error& e) {
    throw ConfigError(e.what());
  }
}

void applyOverride(json& config, const std::string& assignment) {
  try {
    settings::applyOverride(config, assignment);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
}

dem::SimulationConfig loadSimulationConfig(const std::string& path) {
  const json j = loadConfigJson(path);
  try {
    return simulationConfigFromJson(j);
  } catch (const ConfigError& e) {
    throw ConfigError("config " + path + ": " + e.what());
  }
}

}  // namespace io
