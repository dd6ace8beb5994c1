#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace gw {

// 64-bit FNV-1a of some bytes, as 16 hex digits: a name for a file's contents or a key (not a
// cryptographic hash).
inline std::string fnv1a_hex(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace gw
