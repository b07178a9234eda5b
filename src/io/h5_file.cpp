#include "io/h5_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace io {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("HDF5 file " + path + ": " + what);
}

std::size_t elementCount(const Shape& shape) {
  return std::accumulate(shape.begin(), shape.end(), std::size_t{1}, std::multiplies<>());
}

// Silences HDF5's own error stack printing; errors are reported by exceptions.
struct QuietErrors {
  QuietErrors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
const QuietErrors quiet_errors;

template <typename T>
void writeDataset(hid_t file, const std::string& path, const std::string& name, hid_t type,
                  const std::vector<T>& data, const Shape& shape) {
  if (elementCount(shape) != data.size())
    fail(path, "dataset " + name + ": shape does not match " + std::to_string(data.size()) + " values");
  std::vector<hsize_t> dims(shape.begin(), shape.end());
  hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
  // Chunked + deflate for the large arrays keeps a run file small (tens of MB).
  if (data.size() > 4096 && !dims.empty()) {
    std::vector<hsize_t> chunk = dims;
    const hsize_t max_chunk = 262144;
    for (std::size_t k = 0; k < chunk.size(); ++k) {
      hsize_t total = std::accumulate(chunk.begin(), chunk.end(), hsize_t{1}, std::multiplies<>());
      if (total <= max_chunk) break;
      hsize_t rest = std::max<hsize_t>(1, total / chunk[k]);
      chunk[k] = std::max<hsize_t>(1, max_chunk / rest);
    }
    H5Pset_chunk(plist, static_cast<int>(chunk.size()), chunk.data());
    H5Pset_shuffle(plist);
    H5Pset_deflate(plist, 4);
  }
  hid_t set = H5Dcreate2(file, name.c_str(), type, space, H5P_DEFAULT, plist, H5P_DEFAULT);
  H5Pclose(plist);
  H5Sclose(space);
  if (set < 0) fail(path, "cannot create dataset " + name);
  herr_t status = H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  H5Dclose(set);
  if (status < 0) fail(path, "cannot write dataset " + name);
}

template <typename T>
std::vector<T> readDataset(hid_t file, const std::string& path, const std::string& name, hid_t type,
                           Shape* shape) {
  hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (set < 0) fail(path, "missing dataset " + name);
  hid_t space = H5Dget_space(set);
  int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  Shape s(dims.begin(), dims.end());
  std::vector<T> data(elementCount(s));
  herr_t status = H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  H5Dclose(set);
  if (status < 0) fail(path, "cannot read dataset " + name + " (truncated or corrupt file?)");
  if (shape) *shape = s;
  return data;
}

}  // namespace

H5Writer::H5Writer(const std::string& path) : path_(path) {
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) fail(path, "cannot create (is the folder writable?)");
}

H5Writer::~H5Writer() {
  if (file_ >= 0) H5Fclose(file_);
}

void H5Writer::close() {
  if (file_ < 0) return;
  herr_t status = H5Fclose(file_);
  file_ = -1;
  if (status < 0) fail(path_, "cannot close (disk full?)");
}

void H5Writer::ensureGroups(const std::string& name) {
  for (std::size_t pos = name.find('/', 1); pos != std::string::npos; pos = name.find('/', pos + 1)) {
    std::string group = name.substr(0, pos);
    if (H5Lexists(file_, group.c_str(), H5P_DEFAULT) > 0) continue;
    hid_t g = H5Gcreate2(file_, group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0) fail(path_, "cannot create group " + group);
    H5Gclose(g);
  }
}

void H5Writer::writeDoubles(const std::string& name, const std::vector<double>& data, const Shape& shape) {
  ensureGroups(name);
  writeDataset(file_, path_, name, H5T_NATIVE_DOUBLE, data, shape);
}

void H5Writer::writeInts(const std::string& name, const std::vector<std::int64_t>& data, const Shape& shape) {
  ensureGroups(name);
  writeDataset(file_, path_, name, H5T_NATIVE_INT64, data, shape);
}

void H5Writer::writeScalar(const std::string& name, double value) {
  ensureGroups(name);
  writeDataset(file_, path_, name, H5T_NATIVE_DOUBLE, std::vector<double>{value}, Shape{});
}

void H5Writer::writeString(const std::string& name, const std::string& value) {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  hid_t space = H5Screate(H5S_SCALAR);
  if (H5Aexists(file_, name.c_str()) > 0) H5Adelete(file_, name.c_str());
  hid_t attr = H5Acreate2(file_, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  herr_t status = attr < 0 ? -1 : H5Awrite(attr, type, value.empty() ? "" : value.data());
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  if (status < 0) fail(path_, "cannot write attribute " + name);
}

H5Reader::H5Reader(const std::string& path) : path_(path) {
  if (H5Fis_hdf5(path.c_str()) <= 0) fail(path, "missing or not an HDF5 file");
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) fail(path, "cannot open (truncated or corrupt?)");
}

H5Reader::~H5Reader() {
  if (file_ >= 0) H5Fclose(file_);
}

bool H5Reader::has(const std::string& name) const {
  // Check each link on the way, since H5Lexists fails on a missing parent group.
  for (std::size_t pos = name.find('/', 1);; pos = name.find('/', pos + 1)) {
    std::string part = name.substr(0, pos);
    if (H5Lexists(file_, part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (pos == std::string::npos) return true;
  }
}

std::vector<double> H5Reader::readDoubles(const std::string& name, Shape* shape) const {
  if (!has(name)) fail(path_, "missing dataset " + name);
  return readDataset<double>(file_, path_, name, H5T_NATIVE_DOUBLE, shape);
}

std::vector<std::int64_t> H5Reader::readInts(const std::string& name, Shape* shape) const {
  if (!has(name)) fail(path_, "missing dataset " + name);
  return readDataset<std::int64_t>(file_, path_, name, H5T_NATIVE_INT64, shape);
}

double H5Reader::readScalar(const std::string& name) const {
  std::vector<double> v = readDoubles(name);
  if (v.size() != 1) fail(path_, "dataset " + name + " is not a scalar");
  return v[0];
}

bool H5Reader::hasString(const std::string& name) const { return H5Aexists(file_, name.c_str()) > 0; }

std::string H5Reader::readString(const std::string& name) const {
  if (!hasString(name)) fail(path_, "missing attribute " + name);
  hid_t attr = H5Aopen(file_, name.c_str(), H5P_DEFAULT);
  hid_t type = H5Aget_type(attr);
  std::size_t size = H5Tget_size(type);
  std::string value(size, '\0');
  hid_t mem = H5Tcopy(H5T_C_S1);
  H5Tset_size(mem, size);
  H5Tset_strpad(mem, H5T_STR_NULLPAD);
  herr_t status = H5Aread(attr, mem, value.data());
  H5Tclose(mem);
  H5Tclose(type);
  H5Aclose(attr);
  if (status < 0) fail(path_, "cannot read attribute " + name);
  value.resize(value.find('\0') == std::string::npos ? value.size() : value.find('\0'));
  return value;
}

}  // namespace io
