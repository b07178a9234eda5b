#include "io/manifest.hpp"

#include <sys/utsname.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/sha256.hpp"

namespace io {

std::string sha256File(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + " to hash it (missing?)");
  Sha256 hash;
  std::vector<char> block(1 << 16);
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    hash.update(reinterpret_cast<const unsigned char*>(block.data()), static_cast<std::size_t>(in.gcount()));
  }
  return hash.hexDigest();
}

FileRecord recordFile(const std::string& path) {
  return FileRecord{path, sha256File(path), std::filesystem::file_size(path)};
}

// Read when the stage runs, not when it was configured: a CMake reconfigure then changes
// no executable, and make reruns only the stages whose executables the build changed.
std::string programVersion() {
  const std::string command = "git -C '" + std::string(GR_SOURCE_DIR) + "' describe --always --dirty --tags 2>/dev/null";
  std::string out;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[256];
    while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
    if (pclose(pipe) != 0) out.clear();
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

std::string executableSha256() {
  try {
    return sha256File("/proc/self/exe");
  } catch (const std::runtime_error&) {
    return "unknown";
  }
}

std::string machineDescription() {
  utsname u{};
  uname(&u);
  char host[256] = {0};
  gethostname(host, sizeof(host) - 1);
  return std::string(host) + " " + u.sysname + " " + u.release + " " + u.machine + ", " +
         std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) + " cores";
}

namespace {

nlohmann::json toJson(const FileRecord& f) {
  return {{"path", f.path}, {"sha256", f.sha256}, {"size", f.size}};
}

FileRecord fileFromJson(const nlohmann::json& j) {
  return FileRecord{j.at("path").get<std::string>(), j.at("sha256").get<std::string>(),
                    j.at("size").get<std::uintmax_t>()};
}

}  // namespace

nlohmann::json toJson(const Manifest& m) {
  nlohmann::json j;
  j["stage"] = m.stage;
  j["version"] = m.version;
  j["executable_sha256"] = m.executable_sha256;
  j["config"] = m.config;
  j["inputs"] = nlohmann::json::array();
  for (const auto& f : m.inputs) j["inputs"].push_back(toJson(f));
  j["outputs"] = nlohmann::json::array();
  for (const auto& f : m.outputs) j["outputs"].push_back(toJson(f));
  j["seed"] = m.seed;
  j["threads"] = m.threads;
  j["wall_seconds"] = m.wall_seconds;
  j["machine"] = m.machine;
  j["extra"] = m.extra;
  return j;
}

void writeManifest(const std::string& path, Manifest manifest) {
  if (manifest.version.empty()) manifest.version = programVersion();
  if (manifest.executable_sha256.empty()) manifest.executable_sha256 = executableSha256();
  if (manifest.machine.empty()) manifest.machine = machineDescription();
  writeTextAtomically(path, toJson(manifest).dump(2) + "\n");
}

Manifest readVerifiedManifest(const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(readText(path));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("manifest " + path + " is not valid JSON: " + e.what());
  }
  Manifest m;
  try {
    m.stage = j.at("stage").get<std::string>();
    m.version = j.at("version").get<std::string>();
    m.executable_sha256 = j.value("executable_sha256", "");
    m.config = j.at("config");
    for (const auto& f : j.at("inputs")) m.inputs.push_back(fileFromJson(f));
    for (const auto& f : j.at("outputs")) m.outputs.push_back(fileFromJson(f));
    m.seed = j.at("seed").get<long long>();
    m.threads = j.at("threads").get<int>();
    m.wall_seconds = j.at("wall_seconds").get<double>();
    m.machine = j.at("machine").get<std::string>();
    if (j.contains("extra")) m.extra = j.at("extra");
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("manifest " + path + " lacks a field: " + e.what());
  }
  for (auto& f : m.outputs) {
    // a path recorded relative to another directory, or a folder moved: the outputs lie
    // beside their manifest, and the sha256 says whether it is the same file
    if (!std::filesystem::exists(f.path)) {
      const std::string beside =
          (std::filesystem::path(path).parent_path() / std::filesystem::path(f.path).filename()).string();
      if (!std::filesystem::exists(beside))
        throw std::runtime_error("manifest " + path + ": output " + f.path + " is missing (nor beside it, " +
                                 beside + ")");
      f.path = beside;
    }
    const std::string actual = sha256File(f.path);
    if (actual != f.sha256)
      throw std::runtime_error("manifest " + path + ": output " + f.path + " has sha256 " + actual +
                               " but the manifest records " + f.sha256 + " (edited or truncated?)");
  }
  return m;
}

std::string manifestPathBeside(const std::string& data_path) {
  const std::string suffix = ".h5";
  if (data_path.size() > suffix.size() && data_path.compare(data_path.size() - suffix.size(), suffix.size(), suffix) == 0)
    return data_path.substr(0, data_path.size() - suffix.size()) + ".manifest.json";
  return data_path + ".manifest.json";
}

std::string outputEndingIn(const Manifest& m, const std::string& suffix, const std::string& manifest_path) {
  for (const FileRecord& f : m.outputs)
    if (f.path.size() > suffix.size() && f.path.compare(f.path.size() - suffix.size(), suffix.size(), suffix) == 0)
      return f.path;
  throw std::runtime_error("manifest " + manifest_path + " lists no output ending in " + suffix);
}

}  // namespace io
