#pragma once
// One dataset of an HDF5 file read whole for a test; a missing file or dataset fails the test
// (and gives an empty vector), naming what was missing.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "hotbed/io/hdf5_file.h"

namespace hotbed::test_support {

template <typename T>
std::vector<T> read(const std::filesystem::path& file, const std::string& path) {
  auto f = io::Hdf5File::open(file);
  EXPECT_TRUE(f.ok()) << file;
  if (!f.ok()) return {};
  auto data = f->read<T>(path);
  EXPECT_TRUE(data.ok()) << path << ": " << (data.ok() ? "" : data.error().message);
  return data.ok() ? *data : std::vector<T>{};
}

}  // namespace hotbed::test_support
