#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace io {

std::string temporaryPath(const std::string& final_path) { return final_path + ".tmp"; }

void commitFile(const std::string& tmp_path, const std::string& final_path) {
  int fd = ::open(tmp_path.c_str(), O_RDONLY);
  if (fd < 0) throw std::runtime_error("cannot open " + tmp_path + " to commit it as " + final_path);
  bool synced = ::fsync(fd) == 0;
  ::close(fd);
  if (!synced) {
    std::remove(tmp_path.c_str());
    throw std::runtime_error("cannot flush " + tmp_path + " to disk (disk full?)");
  }
  if (std::rename(tmp_path.c_str(), final_path.c_str()) != 0) {
    std::remove(tmp_path.c_str());
    throw std::runtime_error("cannot rename " + tmp_path + " to " + final_path);
  }
}

void writeTextAtomically(const std::string& final_path, const std::string& text) {
  const std::string tmp = temporaryPath(final_path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot create " + tmp + " (is the folder writable?)");
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      throw std::runtime_error("cannot write " + tmp + " (disk full?)");
    }
  }
  commitFile(tmp, final_path);
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + " (missing?)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace io
