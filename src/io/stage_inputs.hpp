// How a stage finds its inputs and names its outputs: a manifest resolved to its
// verified output, JSON read with the file named in every error, path stems.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace io {

bool endsWith(const std::string& text, const std::string& suffix);

// A .manifest.json is verified (every output's sha256) and its output ending in
// `suffix` returned (".h5", or ".json": the first JSON output that is not a manifest);
// any other existing file is returned as it is. Throws naming the path.
std::string resolveOutput(const std::string& path, const std::string& suffix);
inline std::string resolveH5(const std::string& path) { return resolveOutput(path, ".h5"); }
inline std::string resolveJson(const std::string& path) { return resolveOutput(path, ".json"); }

// The file parsed as JSON; throws "PATH: not valid JSON (...)".
nlohmann::json readJsonFile(const std::string& path);

// out/x/fits.json -> out/x/fits: the stem every output of a stage shares.
std::string pathStem(const std::string& path);
// build/x/rheology/bin_D8.manifest.json (or .h5) -> bin_D8.
std::string caseName(const std::string& path);

}  // namespace io
