// The manifest beside every stage output (doc/DESIGN.md Sec. 1): stage, program version,
// the resolved config, inputs and outputs with sha256 and size, seed, threads,
// wall time, machine, per-phase timers. A stage reads its inputs through their
// manifests and refuses any whose recorded hash does not match the file.
#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace io {

struct FileRecord {
  std::string path;
  std::string sha256;
  std::uintmax_t size = 0;
};

struct Manifest {
  std::string stage;
  std::string version;       // git describe of the source tree when the stage ran
  std::string executable_sha256;  // the stage's own executable: which build wrote it
  nlohmann::json config;     // fully resolved config
  std::vector<FileRecord> inputs;
  std::vector<FileRecord> outputs;
  long long seed = -1;
  int threads = 1;
  double wall_seconds = 0.0;
  std::string machine;
  nlohmann::json extra = nlohmann::json::object();  // stage-specific facts (timers, counts)
};

std::string sha256File(const std::string& path);
FileRecord recordFile(const std::string& path);  // hashes it now
std::string programVersion();     // git describe of the source tree, now
std::string executableSha256();   // sha256 of the running executable
std::string machineDescription();

// Fills version and machine, writes atomically as pretty JSON.
void writeManifest(const std::string& path, Manifest manifest);
// Reads a manifest and checks that every output it lists exists with the recorded
// sha256; throws std::runtime_error naming the manifest, the file and the problem. An
// output not found at its recorded path is looked for beside the manifest (a path
// relative to the directory the stage ran in, or a folder moved), and its path in the
// result is the one found.
Manifest readVerifiedManifest(const std::string& path);
nlohmann::json toJson(const Manifest& manifest);
// The manifest beside a data file: X.h5 -> X.manifest.json (any other name gets
// .manifest.json appended).
std::string manifestPathBeside(const std::string& data_path);
// The one output of `manifest` whose path ends in `suffix` (".h5": a stage's data
// file); throws naming the manifest when there is none.
std::string outputEndingIn(const Manifest& manifest, const std::string& suffix, const std::string& manifest_path);

}  // namespace io
