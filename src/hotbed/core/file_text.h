#pragma once
// A whole file as bytes: case files, token files, certificates, particle files and the cost
// model are small and read at once, each caller saying in its own words what it missed.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>

namespace hotbed {

/// The bytes of `path`, "" for an empty file; nullopt when it cannot be opened or read.
inline std::optional<std::string> read_file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return std::nullopt;
  return text;
}

}  // namespace hotbed
