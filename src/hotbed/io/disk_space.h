#pragma once
// Room on the disk before a write: HDF5 that runs out of space mid-write leaves a file it can
// no longer close (its destructor then crashes the process), so the writers check first and
// refuse with an error that names the disk, the bytes free and the bytes needed.

#include <cstdint>
#include <filesystem>
#include <string>
#include <system_error>

#include "hotbed/core/error.h"

namespace hotbed::io {

/// Kept free beyond each write's own size [bytes].
inline constexpr std::uintmax_t kDiskMargin = 2u << 20;

/// OK when the disk holding `dir` has `bytes` + kDiskMargin free (or its space is unknown).
inline Status check_disk_space(const std::filesystem::path& dir, std::uintmax_t bytes,
                               const std::string& what) {
  std::error_code ec;
  const auto space = std::filesystem::space(dir, ec);
  if (ec || space.available >= bytes + kDiskMargin) return {};
  return Error{"the disk of " + dir.string() + " is full: " + std::to_string(space.available) +
               " bytes free, " + what + " needs about " + std::to_string(bytes) + " and " +
               std::to_string(kDiskMargin) + " more are kept free (No space left on device)"};
}

}  // namespace hotbed::io
