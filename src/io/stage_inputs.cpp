#include "io/stage_inputs.hpp"

#include <filesystem>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/manifest.hpp"

namespace io {

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string resolveOutput(const std::string& path, const std::string& suffix) {
  if (!std::filesystem::exists(path)) throw std::runtime_error("input " + path + " does not exist");
  if (!endsWith(path, ".manifest.json")) return path;
  return outputEndingIn(readVerifiedManifest(path), suffix, path);
}

nlohmann::json readJsonFile(const std::string& path) {
  try {
    return nlohmann::json::parse(readText(path));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not valid JSON (" + e.what() + ")");
  }
}

std::string pathStem(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path() / p.stem()).string();
}

std::string caseName(const std::string& path) {
  std::string name = std::filesystem::path(path).filename().string();
  for (const std::string suffix : {".manifest.json", ".h5"})
    if (endsWith(name, suffix)) return name.substr(0, name.size() - suffix.size());
  return name;
}

}  // namespace io
