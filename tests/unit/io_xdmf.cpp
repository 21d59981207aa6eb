// XDMF index text: group names, one grid per non-empty snapshot, escaping, atomic writes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "hotbed/io/xdmf.h"

namespace fs = std::filesystem;
using hotbed::io::results_xdmf;
using hotbed::io::snapshot_group;
using hotbed::io::write_text_atomically;
using hotbed::io::XdmfSnapshot;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Xdmf, SnapshotGroupsHaveSixDigits) {
  EXPECT_EQ(snapshot_group(0), "/snapshots/000000");
  EXPECT_EQ(snapshot_group(42), "/snapshots/000042");
  EXPECT_EQ(snapshot_group(999999), "/snapshots/999999");
}

TEST(Xdmf, OneUniformGridPerSnapshotWithParticles) {
  const std::vector<XdmfSnapshot> snapshots{{0, 0.0, 10}, {1, 0.5, 0}, {2, 1.0, 12}};
  const std::string text = results_xdmf(snapshots, "results.h5");
  EXPECT_EQ(count(text, "GridType=\"Uniform\""), 2u);
  EXPECT_EQ(count(text, "CollectionType=\"Temporal\""), 1u);
  EXPECT_EQ(count(text, "results.h5:/snapshots/000001/"), 0u);  // empty: left out
  EXPECT_EQ(count(text, "results.h5:/snapshots/000002/"), 5u);
  EXPECT_NE(text.find("<Time Value=\"1\"/>"), std::string::npos);
  EXPECT_NE(text.find("NumberOfElements=\"12\""), std::string::npos);
  EXPECT_NE(text.find("Dimensions=\"12 3\""), std::string::npos);
}

TEST(Xdmf, GasFieldsFormASecondCollectionOnARectilinearMesh) {
  const hotbed::io::XdmfGasGrid grid{4, 8, 0.012, 0.001, 0.024};
  const std::vector<XdmfSnapshot> snapshots{{0, 0.0, 10, {}}, {1, 0.5, 10, grid}};
  const std::string text = results_xdmf(snapshots, "results.h5");
  EXPECT_EQ(count(text, "CollectionType=\"Temporal\""), 2u);
  EXPECT_EQ(count(text, "TopologyType=\"3DRectMesh\" Dimensions=\"9 2 5\""), 1u);  // z y x nodes
  EXPECT_EQ(count(text, "results.h5:/snapshots/000001/gas/"), 4u);
  EXPECT_EQ(count(text, "results.h5:/snapshots/000000/gas/"), 0u);  // no gas in that one
  EXPECT_NE(text.find("Center=\"Cell\""), std::string::npos);
  EXPECT_NE(text.find("Dimensions=\"5\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">0 "),
            std::string::npos);                                    // x nodes from 0
  EXPECT_NE(text.find(" 0.012</DataItem>"), std::string::npos);    // … to the width
  EXPECT_NE(text.find(">0 0.001</DataItem>"), std::string::npos);  // y nodes
  EXPECT_NE(text.find("Dimensions=\"32 3\""), std::string::npos);  // cell vectors
  // Without gas there is no gas collection at all.
  const std::vector<XdmfSnapshot> dem_only{{0, 0.0, 10, {}}};
  EXPECT_EQ(results_xdmf(dem_only, "results.h5").find("3DRectMesh"), std::string::npos);
}

TEST(Xdmf, AGridMoreThanOneCellThickHasItsNodesInY) {
  const hotbed::io::XdmfGasGrid grid{4, 8, 0.012, 0.009, 0.024, 3};
  const std::vector<XdmfSnapshot> snapshots{{0, 0.0, 10, grid}};
  const std::string text = results_xdmf(snapshots, "results.h5");
  EXPECT_EQ(count(text, "TopologyType=\"3DRectMesh\" Dimensions=\"9 4 5\""), 1u);  // z y x
  // The y axis: 4 nodes 0 … 9 mm.
  EXPECT_NE(text.find("Dimensions=\"4\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">0 "),
            std::string::npos);
  EXPECT_NE(text.find("Dimensions=\"96\" NumberType"), std::string::npos);  // 4 × 3 × 8 cells
  EXPECT_NE(text.find("Dimensions=\"96 3\""), std::string::npos);
}

TEST(Xdmf, TimesAreWrittenExactly) {
  const double t = 0.1 + 0.2;
  const std::vector<XdmfSnapshot> snapshots{{7, t, 1}};
  const std::string text = results_xdmf(snapshots, "results.h5");
  const auto at = text.find("<Time Value=\"");
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(std::stod(text.substr(at + 13)), t);
}

TEST(Xdmf, EscapesTheFileName) {
  const std::vector<XdmfSnapshot> snapshots{{0, 0.0, 1}};
  const std::string text = results_xdmf(snapshots, "a&b<c>.h5");
  EXPECT_NE(text.find("a&amp;b&lt;c&gt;.h5:/snapshots/000000/position"), std::string::npos);
}

TEST(Xdmf, WritesAtomicallyAndNamesUnwritablePaths) {
  std::random_device random;
  const fs::path dir = fs::temp_directory_path() / ("hotbed_io_xdmf_" + std::to_string(::getpid()) +
                                                    "_" + std::to_string(random()));
  fs::create_directories(dir);
  ASSERT_TRUE(write_text_atomically(dir / "a.xmf", "first").ok());
  ASSERT_TRUE(write_text_atomically(dir / "a.xmf", "second").ok());
  std::stringstream read;
  read << std::ifstream(dir / "a.xmf").rdbuf();
  EXPECT_EQ(read.str(), "second");
  EXPECT_FALSE(fs::exists(dir / "a.xmf.tmp"));

  const fs::path blocked = dir / "a.xmf" / "b.xmf";  // under a regular file
  const auto status = write_text_atomically(blocked, "x");
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find(blocked.string()), std::string::npos)
      << status.error().message;
  std::error_code ec;
  fs::remove_all(dir, ec);
}

}  // namespace
