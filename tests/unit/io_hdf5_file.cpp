// Hdf5File: round trips of every dataset and attribute type, extendable datasets, listing,
// and errors that name the file and the path instead of throwing or printing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "hotbed/io/hdf5_file.h"

namespace fs = std::filesystem;
using hotbed::Vec3;
using hotbed::io::Access;
using hotbed::io::Hdf5File;

namespace {

class Hdf5FileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    dir_ = fs::temp_directory_path() /
           ("hotbed_io_hdf5_" + std::to_string(::getpid()) + "_" + std::to_string(random()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  Hdf5File create(const std::string& name = "test.h5") {
    auto file = Hdf5File::create(dir_ / name);
    EXPECT_TRUE(file.ok()) << file.error().to_string();
    return std::move(file.value());
  }
  Hdf5File reopen(const std::string& name = "test.h5", Access access = Access::kReadOnly) {
    auto file = Hdf5File::open(dir_ / name, access);
    EXPECT_TRUE(file.ok()) << file.error().to_string();
    return std::move(file.value());
  }
  fs::path dir_;
};

template <typename T>
std::vector<T> read_ok(const Hdf5File& file, const std::string& path) {
  auto values = file.read<T>(path);
  EXPECT_TRUE(values.ok()) << values.error().to_string();
  return values.ok() ? values.value() : std::vector<T>{};
}

std::vector<std::uint64_t> dims_ok(const Hdf5File& file, const std::string& path) {
  auto dims = file.dimensions(path);
  EXPECT_TRUE(dims.ok()) << dims.error().to_string();
  return dims.ok() ? dims.value() : std::vector<std::uint64_t>{};
}

using Dims = std::vector<std::uint64_t>;

TEST_F(Hdf5FileTest, RoundTripsEveryDatasetType) {
  const std::vector<double> f64{0.0, -1.5, 1e-300, std::numeric_limits<double>::max(), 3.25};
  const std::vector<std::int32_t> i32{0, -1, std::numeric_limits<std::int32_t>::min(),
                                      std::numeric_limits<std::int32_t>::max()};
  const std::vector<std::int64_t> i64{std::numeric_limits<std::int64_t>::min(), -7,
                                      std::numeric_limits<std::int64_t>::max()};
  const std::vector<std::uint64_t> u64{0, 1, std::numeric_limits<std::uint64_t>::max()};
  const std::vector<std::uint8_t> u8{0, 7, 255};
  const std::vector<Vec3> v3{Vec3(1.0, 2.0, 3.0), Vec3(-4.0, 5.5, 1e-9)};
  {
    Hdf5File file = create();
    ASSERT_TRUE(file.write("/a/b/c/f64", f64).ok());
    ASSERT_TRUE(file.write("a/i32", i32).ok());  // the leading '/' is optional
    ASSERT_TRUE(file.write("/i64", i64).ok());
    ASSERT_TRUE(file.write("/u64", u64).ok());
    ASSERT_TRUE(file.write("/u8", u8).ok());
    ASSERT_TRUE(file.write("/vectors/v3", v3).ok());
    ASSERT_TRUE(file.close().ok());
  }
  const Hdf5File file = reopen();
  EXPECT_EQ(read_ok<double>(file, "/a/b/c/f64"), f64);
  EXPECT_EQ(read_ok<std::int32_t>(file, "/a/i32"), i32);
  EXPECT_EQ(read_ok<std::int64_t>(file, "/i64"), i64);
  EXPECT_EQ(read_ok<std::uint64_t>(file, "/u64"), u64);
  EXPECT_EQ(read_ok<std::uint8_t>(file, "/u8"), u8);
  EXPECT_EQ(read_ok<Vec3>(file, "/vectors/v3"), v3);
  EXPECT_EQ(dims_ok(file, "/a/b/c/f64"), (Dims{5}));
  EXPECT_EQ(dims_ok(file, "/vectors/v3"), (Dims{2, 3}));
  // Vec3 data is plain float64 n×3, so it reads back flattened as doubles too.
  EXPECT_EQ(read_ok<double>(file, "/vectors/v3"),
            (std::vector<double>{1.0, 2.0, 3.0, -4.0, 5.5, 1e-9}));
}

TEST_F(Hdf5FileTest, EmptyDatasetsRoundTrip) {
  Hdf5File file = create();
  ASSERT_TRUE(file.write("/empty", std::vector<double>{}).ok());
  ASSERT_TRUE(file.write("/empty_v3", std::vector<Vec3>{}).ok());
  EXPECT_TRUE(read_ok<double>(file, "/empty").empty());
  EXPECT_TRUE(read_ok<Vec3>(file, "/empty_v3").empty());
  EXPECT_EQ(dims_ok(file, "/empty_v3"), (Dims{0, 3}));
}

TEST_F(Hdf5FileTest, RewritingADatasetReplacesIt) {
  Hdf5File file = create();
  ASSERT_TRUE(file.write("/x", std::vector<double>{1, 2, 3}).ok());
  ASSERT_TRUE(file.write("/x", std::vector<double>{4, 5, 6}).ok());  // same shape: in place
  EXPECT_EQ(read_ok<double>(file, "/x"), (std::vector<double>{4, 5, 6}));
  ASSERT_TRUE(file.write("/x", std::vector<double>{7}).ok());  // new shape
  EXPECT_EQ(read_ok<double>(file, "/x"), (std::vector<double>{7}));
  ASSERT_TRUE(file.write("/x", std::vector<std::int32_t>{8, 9}).ok());  // new type
  EXPECT_EQ(read_ok<std::int32_t>(file, "/x"), (std::vector<std::int32_t>{8, 9}));
}

TEST_F(Hdf5FileTest, ReadingAsAnotherTypeIsAnErrorNamingBoth) {
  Hdf5File file = create();
  ASSERT_TRUE(file.write("/g/ints", std::vector<std::int32_t>{1, 2}).ok());
  const auto wrong = file.read<double>("/g/ints");
  ASSERT_FALSE(wrong.ok());
  const std::string message = wrong.error().message;
  EXPECT_NE(message.find((dir_ / "test.h5").string()), std::string::npos) << message;
  EXPECT_NE(message.find("/g/ints"), std::string::npos) << message;
  EXPECT_NE(message.find("int32"), std::string::npos) << message;
  EXPECT_NE(message.find("float64"), std::string::npos) << message;
  EXPECT_FALSE(file.read<Vec3>("/g/ints").ok());
}

TEST_F(Hdf5FileTest, AttributesRoundTripOnRootGroupsAndDatasets) {
  // Larger than HDF5's 64 KiB object header limit for a compact attribute.
  std::string big_json = "{\"particles\": [";
  while (big_json.size() < 200'000) big_json += "{\"diameter_m\": 0.001}, ";
  big_json += "{}]}";
  {
    Hdf5File file = create();
    ASSERT_TRUE(file.write("/group/data", std::vector<double>{1.0}).ok());
    ASSERT_TRUE(file.set_attribute("/", "version", "0.1.0").ok());
    ASSERT_TRUE(file.set_attribute("/", "case_json", big_json).ok());
    ASSERT_TRUE(file.set_attribute("/", "label", std::string("T = 120 °C")).ok());
    ASSERT_TRUE(file.set_attribute("/group", "time", 0.125).ok());
    ASSERT_TRUE(file.set_attribute("/group/data", "count", std::int64_t{-42}).ok());
    ASSERT_TRUE(file.set_attribute("/group/data", "big", ~std::uint64_t{0}).ok());
    ASSERT_TRUE(file.set_attribute("/group/data", "threads", 8).ok());    // int → int64
    ASSERT_TRUE(file.set_attribute("/group", "n", std::size_t{5}).ok());  // → uint64
    // Replacing an attribute may change its type.
    ASSERT_TRUE(file.set_attribute("/group", "time", "later").ok());
    ASSERT_TRUE(file.close().ok());
  }
  const Hdf5File file = reopen();
  EXPECT_EQ(file.read_attribute<std::string>("/", "version").value(), "0.1.0");
  EXPECT_EQ(file.read_attribute<std::string>("/", "case_json").value(), big_json);
  EXPECT_EQ(file.read_attribute<std::string>("/", "label").value(), "T = 120 °C");
  EXPECT_EQ(file.read_attribute<std::string>("/group", "time").value(), "later");
  EXPECT_EQ(file.read_attribute<std::int64_t>("/group/data", "count").value(), -42);
  EXPECT_EQ(file.read_attribute<std::uint64_t>("/group/data", "big").value(), ~std::uint64_t{0});
  EXPECT_EQ(file.read_attribute<std::int64_t>("/group/data", "threads").value(), 8);
  EXPECT_EQ(file.read_attribute<std::uint64_t>("/group", "n").value(), 5u);
  EXPECT_TRUE(file.has_attribute("/group/data", "count"));
  EXPECT_FALSE(file.has_attribute("/group/data", "nothing"));
  EXPECT_FALSE(file.has_attribute("/no/such/object", "count"));

  const auto wrong_type = file.read_attribute<double>("/group/data", "count");
  ASSERT_FALSE(wrong_type.ok());
  EXPECT_NE(wrong_type.error().message.find("'count'"), std::string::npos);
  EXPECT_NE(wrong_type.error().message.find("int64"), std::string::npos);
  EXPECT_FALSE(file.read_attribute<std::uint64_t>("/group/data", "count").ok());
  const auto missing = file.read_attribute<std::string>("/group", "absent");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("/group"), std::string::npos);
  EXPECT_NE(missing.error().message.find("'absent'"), std::string::npos);
}

TEST_F(Hdf5FileTest, DoubleAttributeRoundTripsExactly) {
  Hdf5File file = create();
  const double value = 0.1 + 0.2;
  ASSERT_TRUE(file.set_attribute("/", "x", value).ok());
  EXPECT_EQ(file.read_attribute<double>("/", "x").value(), value);
}

TEST_F(Hdf5FileTest, AppendsValuesTo1dDatasetsAcrossChunksAndReopening) {
  std::vector<double> expected;
  {
    Hdf5File file = create();
    for (int i = 0; i < 1500; ++i) {  // several chunks
      expected.push_back(0.5 * i);
      ASSERT_TRUE(file.append("/timeseries/time", 0.5 * i).ok());
      ASSERT_TRUE(file.append("/timeseries/contacts", std::int64_t{i}).ok());
    }
    EXPECT_EQ(dims_ok(file, "/timeseries/time"), (Dims{1500}));
    ASSERT_TRUE(file.close().ok());
  }
  {
    Hdf5File file = reopen("test.h5", Access::kReadWrite);
    ASSERT_TRUE(file.append("/timeseries/time", -1.0).ok());
    expected.push_back(-1.0);
  }
  const Hdf5File file = reopen();
  EXPECT_EQ(read_ok<double>(file, "/timeseries/time"), expected);
  const auto contacts = read_ok<std::int64_t>(file, "/timeseries/contacts");
  ASSERT_EQ(contacts.size(), 1500u);
  EXPECT_EQ(contacts.back(), 1499);
}

TEST_F(Hdf5FileTest, AppendsRowsTo2dDatasets) {
  Hdf5File file = create();
  const std::vector<std::int64_t> a{1, 2, 3, 4};
  const std::vector<std::int64_t> b{5, 6, 7, 8};
  ASSERT_TRUE(file.append_row("/d/counts", a).ok());
  ASSERT_TRUE(file.append_row("/d/counts", std::span<const std::int64_t>(b)).ok());
  EXPECT_EQ(dims_ok(file, "/d/counts"), (Dims{2, 4}));
  EXPECT_EQ(read_ok<std::int64_t>(file, "/d/counts"),
            (std::vector<std::int64_t>{1, 2, 3, 4, 5, 6, 7, 8}));

  const auto narrow = file.append_row("/d/counts", std::vector<std::int64_t>{1, 2, 3});
  ASSERT_FALSE(narrow.ok());
  EXPECT_NE(narrow.error().message.find("/d/counts"), std::string::npos);
  EXPECT_NE(narrow.error().message.find("4 values, got 3"), std::string::npos)
      << narrow.error().message;
  EXPECT_FALSE(file.append_row("/d/counts", std::vector<double>{1, 2, 3, 4}).ok());
  EXPECT_FALSE(file.append("/d/counts", std::int64_t{1}).ok());  // rank 2, not 1
  EXPECT_FALSE(file.append_row("/d/empty", std::vector<double>{}).ok());
  EXPECT_EQ(dims_ok(file, "/d/counts"), (Dims{2, 4}));  // failed appends leave it alone
}

TEST_F(Hdf5FileTest, AppendingToAFixedDatasetOrAnotherTypeFails) {
  Hdf5File file = create();
  ASSERT_TRUE(file.write("/fixed", std::vector<double>{1, 2}).ok());
  const auto fixed = file.append("/fixed", 3.0);
  ASSERT_FALSE(fixed.ok());
  EXPECT_NE(fixed.error().message.find("not extendable"), std::string::npos);
  ASSERT_TRUE(file.append("/grow", 1.0).ok());
  const auto other_type = file.append("/grow", std::int64_t{2});
  ASSERT_FALSE(other_type.ok());
  EXPECT_NE(other_type.error().message.find("float64"), std::string::npos);
  EXPECT_NE(other_type.error().message.find("int64"), std::string::npos);
}

TEST_F(Hdf5FileTest, TruncatesExtendableDatasetsAndRemovesObjects) {
  Hdf5File file = create();
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(file.append("/t/x", std::int64_t{i}).ok());
  ASSERT_TRUE(file.append_row("/t/rows", std::vector<double>{1, 2}).ok());
  ASSERT_TRUE(file.append_row("/t/rows", std::vector<double>{3, 4}).ok());
  ASSERT_TRUE(file.truncate("/t/x", 3).ok());
  ASSERT_TRUE(file.truncate("/t/rows", 1).ok());
  EXPECT_EQ(read_ok<std::int64_t>(file, "/t/x"), (std::vector<std::int64_t>{0, 1, 2}));
  EXPECT_EQ(read_ok<double>(file, "/t/rows"), (std::vector<double>{1, 2}));
  ASSERT_TRUE(file.append("/t/x", std::int64_t{9}).ok());
  EXPECT_EQ(read_ok<std::int64_t>(file, "/t/x"), (std::vector<std::int64_t>{0, 1, 2, 9}));
  const auto grow = file.truncate("/t/x", 10);
  ASSERT_FALSE(grow.ok());
  EXPECT_NE(grow.error().message.find("/t/x"), std::string::npos);
  ASSERT_TRUE(file.write("/fixed", std::vector<double>{1}).ok());
  EXPECT_FALSE(file.truncate("/fixed", 0).ok());

  EXPECT_EQ(file.element_type("/t/x").value(), "int64");
  EXPECT_EQ(file.element_type("/t/rows").value(), "float64");
  EXPECT_FALSE(file.element_type("/t").ok());

  ASSERT_TRUE(file.remove("/t").ok());
  EXPECT_FALSE(file.exists("/t/x"));
  EXPECT_FALSE(file.remove("/t").ok());
  EXPECT_FALSE(file.remove("/").ok());
}

TEST_F(Hdf5FileTest, ListsChildrenAndTellsWhatExists) {
  Hdf5File file = create();
  ASSERT_TRUE(file.write("/s/000002/x", std::vector<double>{1}).ok());
  ASSERT_TRUE(file.write("/s/000000/x", std::vector<double>{1}).ok());
  ASSERT_TRUE(file.write("/s/values", std::vector<double>{1}).ok());
  ASSERT_TRUE(file.create_group("/s/000001").ok());
  ASSERT_TRUE(file.create_group("/s/000001").ok());  // existing: kept
  EXPECT_EQ(file.children("/s").value(),
            (std::vector<std::string>{"000000", "000001", "000002", "values"}));
  EXPECT_EQ(file.children("/").value(), (std::vector<std::string>{"s"}));
  EXPECT_TRUE(file.exists("/"));
  EXPECT_TRUE(file.exists("/s"));
  EXPECT_TRUE(file.exists("/s/000002/x"));
  EXPECT_TRUE(file.exists("s/values"));
  EXPECT_FALSE(file.exists("/s/000003"));
  EXPECT_FALSE(file.exists("/t/u/v"));
  EXPECT_FALSE(file.exists("/s/values/below"));

  const auto missing = file.children("/s/000003");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("/s/000003"), std::string::npos);
  const auto not_group = file.children("/s/values");
  ASSERT_FALSE(not_group.ok());
  const auto under_dataset = file.write("/s/values/below", std::vector<double>{1});
  ASSERT_FALSE(under_dataset.ok());
  EXPECT_NE(under_dataset.error().message.find("not a group"), std::string::npos);
  EXPECT_FALSE(file.write("/s", std::vector<double>{1}).ok());  // a group, not a dataset
  EXPECT_TRUE(file.exists("/s/000000/x"));
}

TEST_F(Hdf5FileTest, UnwritablePathsAreErrorsNamingThePath) {
  // A regular file cannot hold a directory, whatever the user's rights.
  const fs::path blocker = dir_ / "plain_file";
  std::ofstream(blocker) << "x";
  const fs::path target = blocker / "out.h5";
  const auto created = Hdf5File::create(target);
  ASSERT_FALSE(created.ok());
  EXPECT_NE(created.error().message.find(target.string()), std::string::npos)
      << created.error().message;

  const fs::path absent = dir_ / "absent.h5";
  const auto opened = Hdf5File::open(absent);
  ASSERT_FALSE(opened.ok());
  EXPECT_NE(opened.error().message.find(absent.string()), std::string::npos);

  // Not an HDF5 file.
  const auto not_hdf5 = Hdf5File::open(blocker);
  ASSERT_FALSE(not_hdf5.ok());
  EXPECT_NE(not_hdf5.error().message.find(blocker.string()), std::string::npos);
}

TEST_F(Hdf5FileTest, ReadOnlyFilesRefuseWrites) {
  { create(); }
  Hdf5File file = reopen();
  const auto written = file.write("/x", std::vector<double>{1});
  ASSERT_FALSE(written.ok());
  EXPECT_NE(written.error().message.find("/x"), std::string::npos);
  EXPECT_FALSE(file.set_attribute("/", "a", 1.0).ok());
  EXPECT_FALSE(file.append("/y", 1.0).ok());
}

TEST_F(Hdf5FileTest, MissingDatasetErrorNamesFileAndPath) {
  const Hdf5File file = create();
  const auto missing = file.read<double>("/no/such/data");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find((dir_ / "test.h5").string() + ":/no/such/data"),
            std::string::npos)
      << missing.error().message;
  EXPECT_FALSE(file.dimensions("/no/such/data").ok());
  EXPECT_FALSE(file.read<double>("/").ok());
  EXPECT_FALSE(file.read<double>("/../x").ok());
}

TEST_F(Hdf5FileTest, FailuresPrintNothing) {
  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  {
    const auto absent = Hdf5File::open(dir_ / "absent.h5");
    EXPECT_FALSE(absent.ok());
    Hdf5File file = create();
    EXPECT_FALSE(file.read<double>("/missing").ok());
    EXPECT_FALSE(file.read_attribute<double>("/", "missing").ok());
  }
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST_F(Hdf5FileTest, ClosedAndMovedFromFilesReturnErrors) {
  Hdf5File file = create();
  ASSERT_TRUE(file.write("/x", std::vector<double>{1}).ok());
  Hdf5File moved = std::move(file);
  EXPECT_TRUE(moved.is_open());
  EXPECT_FALSE(file.is_open());  // NOLINT: checking the moved-from state on purpose
  EXPECT_FALSE(file.write("/y", std::vector<double>{1}).ok());
  EXPECT_EQ(read_ok<double>(moved, "/x"), (std::vector<double>{1}));
  ASSERT_TRUE(moved.close().ok());
  EXPECT_TRUE(moved.close().ok());
  const auto after = moved.read<double>("/x");
  ASSERT_FALSE(after.ok());
  EXPECT_NE(after.error().message.find("closed"), std::string::npos);
  EXPECT_FALSE(moved.flush().ok());
}

}  // namespace
