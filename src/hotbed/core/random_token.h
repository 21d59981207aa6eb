#pragma once
// Secrets made by hotbed-server: a worker's token for one job attempt, a browser's session id.
// Drawn from std::random_device (the kernel's entropy on Linux), as hex digits.

#include <cstdio>
#include <random>
#include <string>

namespace hotbed {

/// `words` × 32 random bits as 8·words lowercase hex digits (8 words: 256 bits, 64 digits).
inline std::string random_hex_token(int words = 8) {
  std::random_device device;
  std::string token;
  char hex[9];
  for (int i = 0; i < words; ++i) {
    std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(device()));
    token += hex;
  }
  return token;
}

}  // namespace hotbed
