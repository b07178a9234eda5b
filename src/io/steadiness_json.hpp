// The steadiness verdicts (cg/steadiness.hpp) as they go into manifests, and back.
#pragma once
#include <nlohmann/json.hpp>

#include "cg/steadiness.hpp"
#include "io/manifest.hpp"

namespace io {

nlohmann::json toJson(const cg::RunVerdict& verdict, const dem::SteadyConfig& criterion);

// The member's manifest's extra.steadiness.steady; throws naming the manifest when it
// has no verdict (a run of an older program).
bool isSteadyRun(const Manifest& manifest, const std::string& manifest_path);

}  // namespace io
