// Thin HDF5 wrapper: named n-dimensional arrays of double / int64, string and
// scalar attributes on the root. A name with '/' creates the groups on the way
// ("fields/mean/phi"). Errors throw std::runtime_error naming the file and the dataset.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace io {

using Shape = std::vector<std::size_t>;

class H5Writer {
 public:
  explicit H5Writer(const std::string& path);  // creates or truncates `path`
  ~H5Writer();
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;

  void writeDoubles(const std::string& name, const std::vector<double>& data, const Shape& shape);
  void writeInts(const std::string& name, const std::vector<std::int64_t>& data, const Shape& shape);
  void writeScalar(const std::string& name, double value);  // 0-d dataset
  void writeString(const std::string& name, const std::string& value);  // root attribute
  void close();  // flushes and closes; called by the destructor too

 private:
  long long file_ = -1;
  std::string path_;
  void ensureGroups(const std::string& name);
};

class H5Reader {
 public:
  explicit H5Reader(const std::string& path);  // throws if missing or not HDF5
  ~H5Reader();
  H5Reader(const H5Reader&) = delete;
  H5Reader& operator=(const H5Reader&) = delete;

  bool has(const std::string& name) const;  // dataset exists
  std::vector<double> readDoubles(const std::string& name, Shape* shape = nullptr) const;
  std::vector<std::int64_t> readInts(const std::string& name, Shape* shape = nullptr) const;
  double readScalar(const std::string& name) const;
  std::string readString(const std::string& name) const;  // root attribute
  bool hasString(const std::string& name) const;

 private:
  long long file_ = -1;
  std::string path_;
};

}  // namespace io
