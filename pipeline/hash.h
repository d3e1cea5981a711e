// Content hashing for cache keys (SHA-256 through OpenSSL).
#pragma once

#include <string>
#include <string_view>

namespace sp {

// Lower-case hex SHA-256 of the bytes.
std::string sha256Hex(std::string_view bytes);

// Builds a hash from a sequence of fields; each field is length-prefixed, so
// ("ab","c") and ("a","bc") differ.
class KeyHasher {
 public:
  KeyHasher& add(std::string_view field);
  KeyHasher& add(std::string_view name, std::string_view value);
  std::string hex() const { return sha256Hex(buffer_); }

 private:
  std::string buffer_;
};

}  // namespace sp
