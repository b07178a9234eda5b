#include "io/branch_origin.hpp"

#include <stdexcept>

#include "io/checkpoint.hpp"
#include "io/h5_file.hpp"
#include "io/steadiness_json.hpp"

namespace io {

BranchOrigin readBranchOrigin(const std::string& manifest_path, const nlohmann::json& member_config,
                              bool continuation) {
  const Manifest m = readVerifiedManifest(manifest_path);
  // the blocks as compared: a continuation's angle is its own
  auto block = [&](const nlohmann::json& config, const std::string& key) {
    nlohmann::json b = config[key];
    if (continuation && key == "incline" && b.is_object()) b.erase("angle_deg");
    return b;
  };
  for (const char* key : {"system", "particles", "contact", "bin", "incline"}) {
    const bool in_member = member_config.contains(key), in_origin = m.config.contains(key);
    if (in_member != in_origin || (in_member && block(member_config, key) != block(m.config, key)))
      throw std::runtime_error("--from " + manifest_path + ": its config's \"" + key + "\" block differs from " +
                               "this member's (" + (in_origin ? m.config[key].dump() : "none") + " against " +
                               (in_member ? member_config[key].dump() : "none") + ")");
  }
  BranchOrigin origin;
  origin.run_file = outputEndingIn(m, ".h5", manifest_path);
  H5Reader file(origin.run_file);
  if (!file.has("state/x"))
    throw std::runtime_error("--from " + manifest_path + ": " + origin.run_file +
                             " holds no state/ (not a spin-up: run it with --until-steady)");
  origin.state = readSimulationState(file);
  origin.time = origin.state.time;
  origin.steady = isSteadyRun(m, manifest_path);
  origin.files = {recordFile(manifest_path), recordFile(origin.run_file)};
  return origin;
}

}  // namespace io
