// SHA-256 (FIPS 180-4) of a byte stream, for the manifests' file hashes.
#pragma once
#include <cstdint>
#include <string>

namespace io {

class Sha256 {
 public:
  Sha256();
  void update(const unsigned char* data, std::size_t length);
  std::string hexDigest();  // finalises; call once

 private:
  void compress(const unsigned char* block);
  std::uint32_t state_[8];
  unsigned char buffer_[64];
  std::size_t buffered_ = 0;
  std::uint64_t total_bits_ = 0;
};

}  // namespace io
