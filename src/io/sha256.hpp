// SHA-256 of a byte stream, for the manifests' file hashes (OpenSSL's libcrypto).
#pragma once
#include <cstddef>
#include <memory>
#include <string>

namespace io {

class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void update(const unsigned char* data, std::size_t length);
  std::string hexDigest();  // finalises; call once

 private:
  struct Context;
  std::unique_ptr<Context> context_;
};

}  // namespace io
