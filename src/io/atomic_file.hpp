// Outputs are written to "<final>.tmp" and renamed when complete (doc/DESIGN.md Sec. 1),
// so an interrupted stage never leaves a file that looks finished.
#pragma once
#include <string>

namespace io {

std::string temporaryPath(const std::string& final_path);  // "<final>.tmp"
// fsyncs and renames tmp -> final; throws std::runtime_error with both names on failure.
void commitFile(const std::string& tmp_path, const std::string& final_path);
// Writes text atomically (tmp + rename).
void writeTextAtomically(const std::string& final_path, const std::string& text);
std::string readText(const std::string& path);  // throws naming the path

}  // namespace io
