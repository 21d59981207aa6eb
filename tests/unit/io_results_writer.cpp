// ResultsWriter: the DESIGN.md §4 layout of results.h5, timeseries row checks, distributions,
// snapshots, and a results.xmf whose every DataItem resolves to a dataset of its stated shape.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "hotbed/io/hdf5_file.h"
#include "hotbed/io/results_writer.h"
#include "hotbed/particles/particle_store.h"

namespace fs = std::filesystem;
using hotbed::Vec3;
using hotbed::io::Hdf5File;
using hotbed::io::ResultsWriter;
using hotbed::io::RunInfo;
using hotbed::io::RunSummary;
using hotbed::io::TimeseriesRow;
using hotbed::particles::ParticleStore;

namespace {

using Dims = std::vector<std::uint64_t>;

// --- A minimal XML reader: elements, double-quoted attributes, text; enough for XDMF. ---

struct XmlNode {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;
  std::vector<XmlNode> children;
};

class XmlReader {
 public:
  explicit XmlReader(std::string_view text) : s_(text) {}

  // The root element, or nullopt with problem() set when the text is not well formed.
  std::optional<XmlNode> parse() {
    skip_prolog();
    XmlNode root;
    if (!element(root)) return std::nullopt;
    skip_space();
    if (at_ < s_.size()) {
      fail("text after the root element");
      return std::nullopt;
    }
    return root;
  }
  const std::string& problem() const { return problem_; }

 private:
  bool fail(const std::string& why) {
    if (problem_.empty()) problem_ = why + " at offset " + std::to_string(at_);
    return false;
  }
  void skip_space() {
    while (at_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[at_]))) ++at_;
  }
  void skip_prolog() {
    for (;;) {
      skip_space();
      if (s_.substr(at_, 2) == "<?" || s_.substr(at_, 2) == "<!") {
        const auto end = s_.find('>', at_);
        at_ = end == std::string_view::npos ? s_.size() : end + 1;
      } else {
        return;
      }
    }
  }
  std::string name() {
    const std::size_t start = at_;
    while (at_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[at_])) ||
                               s_[at_] == '_' || s_[at_] == ':' || s_[at_] == '-')) {
      ++at_;
    }
    return std::string(s_.substr(start, at_ - start));
  }
  bool element(XmlNode& node) {
    if (at_ >= s_.size() || s_[at_] != '<') return fail("expected '<'");
    ++at_;
    node.name = name();
    if (node.name.empty()) return fail("element without a name");
    for (;;) {
      skip_space();
      if (s_.substr(at_, 2) == "/>") {
        at_ += 2;
        return true;
      }
      if (at_ < s_.size() && s_[at_] == '>') {
        ++at_;
        break;
      }
      const std::string key = name();
      if (key.empty() || s_.substr(at_, 2) != "=\"") {
        return fail("bad attribute in <" + node.name + ">");
      }
      at_ += 2;
      const auto end = s_.find('"', at_);
      if (end == std::string_view::npos) return fail("unterminated value");
      if (!node.attributes.emplace(key, std::string(s_.substr(at_, end - at_))).second) {
        return fail("attribute " + key + " twice");
      }
      at_ = end + 1;
    }
    for (;;) {
      const auto next = s_.find('<', at_);
      if (next == std::string_view::npos) return fail("unclosed element");
      node.text += s_.substr(at_, next - at_);
      at_ = next;
      if (s_.substr(at_, 2) == "</") {
        at_ += 2;
        if (name() != node.name || at_ >= s_.size() || s_[at_] != '>') {
          return fail("mismatched end tag for <" + node.name + ">");
        }
        ++at_;
        return true;
      }
      node.children.emplace_back();
      if (!element(node.children.back())) return false;
    }
  }

  std::string_view s_;
  std::size_t at_ = 0;
  std::string problem_;
};

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

std::vector<const XmlNode*> children_named(const XmlNode& node, const std::string& name) {
  std::vector<const XmlNode*> found;
  for (const auto& child : node.children) {
    if (child.name == name) found.push_back(&child);
  }
  return found;
}

Dims parse_dims(const std::string& text) {
  std::istringstream in(text);
  Dims dims;
  for (std::uint64_t d; in >> d;) dims.push_back(d);
  return dims;
}

// --- Fixture ---

class ResultsWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    dir_ = fs::temp_directory_path() /
           ("hotbed_io_results_" + std::to_string(::getpid()) + "_" + std::to_string(random()));
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  RunInfo info() const {
    RunInfo run;
    run.case_json = R"({"name": "demo", "seed": 7})";
    run.seed = 7;
    run.threads = 4;
    return run;
  }
  ResultsWriter create() {
    auto writer = ResultsWriter::create(dir_, info());
    EXPECT_TRUE(writer.ok()) << writer.error().to_string();
    return std::move(writer.value());
  }
  Hdf5File open_results() const {
    auto file = Hdf5File::open(dir_ / "results.h5");
    EXPECT_TRUE(file.ok()) << file.error().to_string();
    return std::move(file.value());
  }
  static TimeseriesRow row(double t, std::int64_t contacts) {
    TimeseriesRow r;
    r.add("time", t)
        .add("contacts", contacts)
        .add("agglomerate_count", std::int64_t{2})
        .add("mean_particle_temperature", 380.0 + t);
    return r;
  }
  static ParticleStore particles(std::size_t n) {
    ParticleStore p;
    for (std::size_t i = 0; i < n; ++i) {
      const double x = static_cast<double>(i);
      p.add(Vec3(x, 2 * x, 3 * x), Vec3(-x, 0.5, 0.0), Vec3::Zero(), 0.5e-3 + 1e-5 * x, 920.0,
            368.15 + x, 0);
    }
    if (n > 1) p.body[1] = 0;
    return p;
  }
  fs::path dir_;
};

TEST_F(ResultsWriterTest, WritesRootAttributesAndTopLevelGroups) {
  ResultsWriter writer = create();
  {
    const Hdf5File file = open_results();
    EXPECT_EQ(file.read_attribute<std::string>("/", "hotbed_version").value(), HOTBED_VERSION);
    EXPECT_EQ(file.read_attribute<std::string>("/", "case_json").value(), info().case_json);
    EXPECT_EQ(file.read_attribute<std::uint64_t>("/", "seed").value(), 7u);
    EXPECT_EQ(file.read_attribute<std::int64_t>("/", "threads").value(), 4);
    EXPECT_EQ(file.read_attribute<std::string>("/", "status").value(), "RUNNING");
    for (const char* group : {"/timeseries", "/distributions", "/profiles", "/snapshots"}) {
      EXPECT_TRUE(file.exists(group)) << group;
    }
  }
  ASSERT_TRUE(writer.finish(RunSummary{12.5, 1'000'000, "SUCCEEDED"}).ok());
  const Hdf5File file = open_results();
  EXPECT_EQ(file.read_attribute<double>("/", "wall_seconds").value(), 12.5);
  EXPECT_EQ(file.read_attribute<std::int64_t>("/", "particle_steps").value(), 1'000'000);
  EXPECT_EQ(file.read_attribute<std::string>("/", "status").value(), "SUCCEEDED");
}

TEST_F(ResultsWriterTest, TimeseriesStoresCountsAsInt64AndTheRestAsFloat64) {
  ResultsWriter writer = create();
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(writer.append_timeseries(row(0.1 * i, 10 * i)).ok());
  ASSERT_TRUE(writer.finish(RunSummary{1.0, 3, "SUCCEEDED"}).ok());

  const Hdf5File file = open_results();
  EXPECT_EQ(file.children("/timeseries").value(),
            (std::vector<std::string>{"agglomerate_count", "contacts", "mean_particle_temperature",
                                      "time"}));
  EXPECT_EQ(file.read<std::int64_t>("/timeseries/contacts").value(),
            (std::vector<std::int64_t>{0, 10, 20}));
  EXPECT_EQ(file.read<std::int64_t>("/timeseries/agglomerate_count").value().size(), 3u);
  EXPECT_EQ(file.read<double>("/timeseries/time").value(), (std::vector<double>{0.0, 0.1, 0.2}));
  EXPECT_FALSE(file.read<double>("/timeseries/contacts").ok());
  EXPECT_FALSE(file.read<std::int64_t>("/timeseries/time").ok());
}

TEST_F(ResultsWriterTest, MismatchedTimeseriesRowsAreErrorsNamingTheColumn) {
  ResultsWriter writer = create();
  ASSERT_TRUE(writer.append_timeseries(row(0.0, 1)).ok());

  TimeseriesRow missing;
  missing.add("time", 0.1).add("agglomerate_count", 2).add("mean_particle_temperature", 1.0);
  const auto missing_status = writer.append_timeseries(missing);
  ASSERT_FALSE(missing_status.ok());
  EXPECT_NE(missing_status.error().message.find("'contacts'"), std::string::npos)
      << missing_status.error().message;
  EXPECT_NE(missing_status.error().message.find("missing"), std::string::npos);

  TimeseriesRow extra = row(0.1, 1);
  extra.add("bridges", 3);
  const auto extra_status = writer.append_timeseries(extra);
  ASSERT_FALSE(extra_status.ok());
  EXPECT_NE(extra_status.error().message.find("'bridges'"), std::string::npos)
      << extra_status.error().message;

  TimeseriesRow retyped;
  retyped.add("time", 0.1)
      .add("contacts", 1.0)
      .add("agglomerate_count", 2)
      .add("mean_particle_temperature", 1.0);
  const auto retyped_status = writer.append_timeseries(retyped);
  ASSERT_FALSE(retyped_status.ok());
  EXPECT_NE(retyped_status.error().message.find("'contacts'"), std::string::npos);
  EXPECT_NE(retyped_status.error().message.find("int64"), std::string::npos);
  EXPECT_NE(retyped_status.error().message.find("float64"), std::string::npos);

  TimeseriesRow twice = row(0.1, 1);
  twice.columns.back().name = "time";
  EXPECT_FALSE(writer.append_timeseries(twice).ok());
  EXPECT_FALSE(writer.append_timeseries(TimeseriesRow{}).ok());

  // The same columns in another order are fine.
  TimeseriesRow reordered;
  reordered.add("mean_particle_temperature", 2.0)
      .add("agglomerate_count", 0)
      .add("contacts", 5)
      .add("time", 0.2);
  ASSERT_TRUE(writer.append_timeseries(reordered).ok());

  ASSERT_TRUE(writer.finish(RunSummary{}).ok());
  const Hdf5File file = open_results();
  for (const char* column :
       {"time", "contacts", "agglomerate_count", "mean_particle_temperature"}) {
    EXPECT_EQ(file.dimensions(std::string("/timeseries/") + column).value(), (Dims{2}))
        << column << ": rejected rows must leave no trace";
  }
  EXPECT_FALSE(file.exists("/timeseries/bridges"));
  EXPECT_EQ(file.read<std::int64_t>("/timeseries/contacts").value(),
            (std::vector<std::int64_t>{1, 5}));
}

TEST_F(ResultsWriterTest, BadColumnNamesAreRejectedOnTheFirstRow) {
  ResultsWriter writer = create();
  TimeseriesRow bad;
  bad.add("a/b", 1.0);
  const auto status = writer.append_timeseries(bad);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("'a/b'"), std::string::npos);
}

TEST_F(ResultsWriterTest, DistributionsKeepEdgesOnceAndCountsPerFrame) {
  ResultsWriter writer = create();
  using Counts = std::vector<std::int64_t>;
  const std::vector<double> edges{0.5, 1.5, 2.5, 3.5};
  ASSERT_TRUE(writer.append_distribution("agglomerate_size", edges, Counts{10, 2, 1}).ok());
  ASSERT_TRUE(writer.append_distribution("agglomerate_size", edges, Counts{8, 3, 1}).ok());
  const std::vector<double> time_edges{1e-6, 1e-5};
  ASSERT_TRUE(writer.append_distribution("contact_time", time_edges, Counts{4}).ok());

  const std::vector<double> other_edges{0.5, 1.5, 2.5, 4.5};
  const auto changed = writer.append_distribution("agglomerate_size", other_edges, Counts{1, 1, 1});
  ASSERT_FALSE(changed.ok());
  EXPECT_NE(changed.error().message.find("/distributions/agglomerate_size/bin_edges"),
            std::string::npos)
      << changed.error().message;
  const auto sizes = writer.append_distribution("agglomerate_size", edges, Counts{1, 1});
  ASSERT_FALSE(sizes.ok());
  EXPECT_NE(sizes.error().message.find("bins + 1"), std::string::npos);
  ASSERT_TRUE(writer.finish(RunSummary{}).ok());

  const Hdf5File file = open_results();
  EXPECT_EQ(file.children("/distributions/agglomerate_size").value(),
            (std::vector<std::string>{"bin_edges", "counts"}));
  EXPECT_EQ(file.read<double>("/distributions/agglomerate_size/bin_edges").value(), edges);
  EXPECT_EQ(file.dimensions("/distributions/agglomerate_size/counts").value(), (Dims{2, 3}));
  EXPECT_EQ(file.read<std::int64_t>("/distributions/agglomerate_size/counts").value(),
            (std::vector<std::int64_t>{10, 2, 1, 8, 3, 1}));
  EXPECT_EQ(file.dimensions("/distributions/contact_time/counts").value(), (Dims{1, 1}));
}

TEST_F(ResultsWriterTest, ProfilesShareTheirCellCentres) {
  ResultsWriter writer = create();
  using Values = std::vector<double>;
  const Values z{0.005, 0.015, 0.025};
  ASSERT_TRUE(writer.append_profile("voidage", z, Values{0.4, 0.5, 0.9}).ok());
  ASSERT_TRUE(writer.append_profile("gas_temperature", z, Values{390.0, 391.0, 392.0}).ok());
  ASSERT_TRUE(writer.append_profile("voidage", z, Values{0.45, 0.55, 0.95}).ok());
  EXPECT_FALSE(writer.append_profile("voidage", Values{0.0, 1.0, 2.0}, Values{1, 2, 3}).ok());
  EXPECT_FALSE(writer.append_profile("voidage", z, Values{1, 2}).ok());
  EXPECT_FALSE(writer.append_profile("z", z, Values{1, 2, 3}).ok());
  ASSERT_TRUE(writer.finish(RunSummary{}).ok());

  const Hdf5File file = open_results();
  EXPECT_EQ(file.read<double>("/profiles/z").value(), z);
  EXPECT_EQ(file.dimensions("/profiles/voidage").value(), (Dims{2, 3}));
  EXPECT_EQ(file.dimensions("/profiles/gas_temperature").value(), (Dims{1, 3}));
}

TEST_F(ResultsWriterTest, SnapshotsHaveTheContractNamesTypesAndShapes) {
  ResultsWriter writer = create();
  const ParticleStore p = particles(5);
  ASSERT_TRUE(writer.write_snapshot(3, 0.25, p).ok());
  ASSERT_TRUE(writer.finish(RunSummary{}).ok());

  const Hdf5File file = open_results();
  EXPECT_EQ(file.children("/snapshots").value(), (std::vector<std::string>{"000003"}));
  const std::string g = "/snapshots/000003";
  EXPECT_EQ(file.children(g).value(),
            (std::vector<std::string>{"body", "position", "radius", "temperature", "velocity"}));
  EXPECT_EQ(file.read_attribute<double>(g, "time").value(), 0.25);
  EXPECT_EQ(file.dimensions(g + "/position").value(), (Dims{5, 3}));
  EXPECT_EQ(file.dimensions(g + "/velocity").value(), (Dims{5, 3}));
  EXPECT_EQ(file.dimensions(g + "/radius").value(), (Dims{5}));
  EXPECT_EQ(file.dimensions(g + "/temperature").value(), (Dims{5}));
  EXPECT_EQ(file.dimensions(g + "/body").value(), (Dims{5}));
  EXPECT_EQ(file.read<Vec3>(g + "/position").value(), p.position.to_vectors());
  EXPECT_EQ(file.read<Vec3>(g + "/velocity").value(), p.velocity.to_vectors());
  EXPECT_EQ(file.read<double>(g + "/radius").value(), p.radius);
  EXPECT_EQ(file.read<double>(g + "/temperature").value(), p.temperature);
  EXPECT_EQ(file.read<std::int32_t>(g + "/body").value(),
            (std::vector<std::int32_t>{-1, 0, -1, -1, -1}));
}

TEST_F(ResultsWriterTest, BadSnapshotsAreErrors) {
  ResultsWriter writer = create();
  const ParticleStore p = particles(2);
  EXPECT_FALSE(writer.write_snapshot(-1, 0.0, p).ok());
  const auto too_big = writer.write_snapshot(1'000'000, 0.0, p);
  ASSERT_FALSE(too_big.ok());
  EXPECT_NE(too_big.error().message.find("1000000"), std::string::npos);
  const std::vector<Vec3> x = p.position, v = p.velocity;
  hotbed::io::SnapshotData uneven{x, v, p.radius, p.temperature, {}};
  const auto uneven_status = writer.write_snapshot(0, 0.0, uneven);
  ASSERT_FALSE(uneven_status.ok());
  EXPECT_NE(uneven_status.error().message.find("/snapshots/000000"), std::string::npos);
}

TEST_F(ResultsWriterTest, XdmfIndexIsWellFormedAndEveryDataItemResolves) {
  ResultsWriter writer = create();
  const std::vector<std::size_t> counts{4, 6, 0, 5};
  const std::vector<double> times{0.0, 0.01, 0.02, 0.03};
  for (std::size_t i = 0; i < counts.size(); ++i) {
    ASSERT_TRUE(writer.write_snapshot(static_cast<int>(i), times[i], particles(counts[i])).ok());
    ASSERT_TRUE(fs::exists(dir_ / "results.xmf")) << "rewritten after every snapshot";
  }
  // Rewriting snapshot 1 with fewer particles updates the index.
  ASSERT_TRUE(writer.write_snapshot(1, 0.01, particles(3)).ok());
  ASSERT_TRUE(writer.finish(RunSummary{}).ok());

  std::stringstream stream;
  stream << std::ifstream(dir_ / "results.xmf").rdbuf();
  const std::string text = stream.str();
  XmlReader reader(text);
  const auto root = reader.parse();
  ASSERT_TRUE(root) << reader.problem() << "\n" << text;
  ASSERT_EQ(root->name, "Xdmf");
  const auto domains = children_named(*root, "Domain");
  ASSERT_EQ(domains.size(), 1u);
  const auto collections = children_named(*domains[0], "Grid");
  ASSERT_EQ(collections.size(), 1u);
  const XmlNode& collection = *collections[0];
  EXPECT_EQ(collection.attributes.at("GridType"), "Collection");
  EXPECT_EQ(collection.attributes.at("CollectionType"), "Temporal");

  const auto grids = children_named(collection, "Grid");
  const std::vector<std::size_t> expected_counts{4, 3, 5};  // the empty snapshot 2 is left out
  const std::vector<double> expected_times{0.0, 0.01, 0.03};
  ASSERT_EQ(grids.size(), expected_counts.size());

  const Hdf5File file = open_results();
  std::size_t items = 0;
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const XmlNode& grid = *grids[g];
    const std::string n = std::to_string(expected_counts[g]);
    EXPECT_EQ(grid.attributes.at("GridType"), "Uniform");
    const auto time = children_named(grid, "Time");
    ASSERT_EQ(time.size(), 1u);
    EXPECT_EQ(std::stod(time[0]->attributes.at("Value")), expected_times[g]);
    const auto topology = children_named(grid, "Topology");
    ASSERT_EQ(topology.size(), 1u);
    EXPECT_EQ(topology[0]->attributes.at("TopologyType"), "Polyvertex");
    EXPECT_EQ(topology[0]->attributes.at("NumberOfElements"), n);
    const auto geometry = children_named(grid, "Geometry");
    ASSERT_EQ(geometry.size(), 1u);
    EXPECT_EQ(geometry[0]->attributes.at("GeometryType"), "XYZ");

    std::map<std::string, std::string> attribute_types;
    std::vector<const XmlNode*> data_items = children_named(*geometry[0], "DataItem");
    for (const XmlNode* attribute : children_named(grid, "Attribute")) {
      attribute_types[attribute->attributes.at("Name")] = attribute->attributes.at("AttributeType");
      EXPECT_EQ(attribute->attributes.at("Center"), "Node");
      for (const XmlNode* item : children_named(*attribute, "DataItem")) data_items.push_back(item);
    }
    EXPECT_EQ(attribute_types, (std::map<std::string, std::string>{{"velocity", "Vector"},
                                                                   {"radius", "Scalar"},
                                                                   {"temperature", "Scalar"},
                                                                   {"body", "Scalar"}}));
    ASSERT_EQ(data_items.size(), 5u);
    for (const XmlNode* item : data_items) {
      ++items;
      EXPECT_EQ(item->attributes.at("Format"), "HDF");
      const std::string reference = trim(item->text);
      const auto colon = reference.find(':');
      ASSERT_NE(colon, std::string::npos) << reference;
      EXPECT_EQ(reference.substr(0, colon), "results.h5") << "relative to the .xmf file";
      ASSERT_TRUE(fs::exists(dir_ / reference.substr(0, colon)));
      const std::string path = reference.substr(colon + 1);
      EXPECT_EQ(path.rfind("/snapshots/00000", 0), 0u) << path;
      const auto dims = file.dimensions(path);
      ASSERT_TRUE(dims.ok()) << dims.error().to_string();
      EXPECT_EQ(dims.value(), parse_dims(item->attributes.at("Dimensions"))) << path;
      EXPECT_EQ(dims.value()[0], expected_counts[g]) << path;
      // The stated number type must be the stored one.
      const bool is_int = item->attributes.at("NumberType") == "Int";
      const std::string precision = item->attributes.at("Precision");
      if (is_int) {
        EXPECT_EQ(precision, "4");
        EXPECT_TRUE(file.read<std::int32_t>(path).ok()) << path;
      } else {
        EXPECT_EQ(item->attributes.at("NumberType"), "Float");
        EXPECT_EQ(precision, "8");
        EXPECT_TRUE(file.read<double>(path).ok()) << path;
      }
    }
  }
  EXPECT_EQ(items, 15u);
}

TEST_F(ResultsWriterTest, CreateReplacesEarlierResults) {
  {
    ResultsWriter writer = create();
    ASSERT_TRUE(writer.append_timeseries(row(0.0, 1)).ok());
    ASSERT_TRUE(writer.write_snapshot(0, 0.0, particles(2)).ok());
    ASSERT_TRUE(writer.finish(RunSummary{1.0, 1, "SUCCEEDED"}).ok());
  }
  ASSERT_TRUE(fs::exists(dir_ / "results.xmf"));
  ResultsWriter writer = create();
  EXPECT_FALSE(fs::exists(dir_ / "results.xmf")) << "a stale index must not survive";
  const Hdf5File file = open_results();
  EXPECT_FALSE(file.exists("/timeseries/time"));
  EXPECT_TRUE(file.children("/snapshots").value().empty());
  EXPECT_EQ(file.read_attribute<std::string>("/", "status").value(), "RUNNING");
}

TEST_F(ResultsWriterTest, FinishedWritersRefuseMoreFrames) {
  ResultsWriter writer = create();
  ASSERT_TRUE(writer.finish(RunSummary{}).ok());
  EXPECT_FALSE(writer.append_timeseries(row(0.0, 1)).ok());
  EXPECT_FALSE(writer.write_snapshot(0, 0.0, particles(1)).ok());
  EXPECT_FALSE(writer.finish(RunSummary{}).ok());
}

TEST_F(ResultsWriterTest, UnwritableDirectoriesAreErrorsNamingThePath) {
  fs::create_directories(dir_);
  const fs::path blocker = dir_ / "plain_file";
  std::ofstream(blocker) << "x";
  const fs::path under_file = blocker / "run";
  const auto blocked = ResultsWriter::create(under_file, info());
  ASSERT_FALSE(blocked.ok());
  EXPECT_NE(blocked.error().message.find(under_file.string()), std::string::npos)
      << blocked.error().message;

  // The directory is fine but results.h5 cannot be created: HDF5's own failure.
  const fs::path run = dir_ / "run";
  fs::create_directories(run / "results.h5");
  const auto unwritable = ResultsWriter::create(run, info());
  ASSERT_FALSE(unwritable.ok());
  EXPECT_NE(unwritable.error().message.find((run / "results.h5").string()), std::string::npos)
      << unwritable.error().message;
}

TEST_F(ResultsWriterTest, ResumeDropsWhatFollowedTheCheckpoint) {
  using Counts = std::vector<std::int64_t>;
  using Values = std::vector<double>;
  const Values edges{1, 2, 3};
  const Values z{0.01, 0.03};
  {
    ResultsWriter writer = create();
    for (int i = 0; i < 5; ++i) {
      ASSERT_TRUE(writer.append_timeseries(row(0.1 * i, i)).ok());
      ASSERT_TRUE(writer.append_distribution("agglomerate_size", edges, Counts{i, 1}).ok());
      ASSERT_TRUE(writer.append_profile("voidage", z, Values{0.4, 0.1 * i}).ok());
    }
    for (int s = 0; s < 4; ++s) ASSERT_TRUE(writer.write_snapshot(s, 0.1 * s, particles(2)).ok());
  }  // dropped without finish(), as by an interrupted run

  auto resumed = ResultsWriter::resume(dir_, 3, 2);
  ASSERT_TRUE(resumed.ok()) << resumed.error().to_string();
  ResultsWriter& writer = *resumed;
  {
    const Hdf5File file = open_results();
    EXPECT_EQ(file.read<std::int64_t>("/timeseries/contacts").value(), (Counts{0, 1, 2}));
    EXPECT_EQ(file.dimensions("/timeseries/time").value(), (Dims{3}));
    EXPECT_EQ(file.dimensions("/distributions/agglomerate_size/counts").value(), (Dims{3, 2}));
    EXPECT_EQ(file.dimensions("/profiles/voidage").value(), (Dims{3, 2}));
    EXPECT_EQ(file.children("/snapshots").value(), (std::vector<std::string>{"000000", "000001"}));
    EXPECT_EQ(file.read_attribute<std::string>("/", "status").value(), "RUNNING");
  }
  std::stringstream xmf;
  xmf << std::ifstream(dir_ / "results.xmf").rdbuf();
  EXPECT_NE(xmf.str().find("/snapshots/000001/position"), std::string::npos);
  EXPECT_EQ(xmf.str().find("/snapshots/000002/"), std::string::npos);

  // The first run's columns and bin edges still bind.
  TimeseriesRow retyped = row(0.3, 3);
  retyped.columns[1].value = 3.0;
  const auto mismatch = writer.append_timeseries(retyped);
  ASSERT_FALSE(mismatch.ok());
  EXPECT_NE(mismatch.error().message.find("'contacts'"), std::string::npos);
  EXPECT_FALSE(writer.append_distribution("agglomerate_size", Values{1, 2, 4}, Counts{1, 1}).ok());
  EXPECT_FALSE(writer.append_profile("voidage", Values{0.0, 0.1}, Values{1, 1}).ok());

  ASSERT_TRUE(writer.append_timeseries(row(0.3, 30)).ok());
  ASSERT_TRUE(writer.append_distribution("agglomerate_size", edges, Counts{9, 9}).ok());
  ASSERT_TRUE(writer.append_profile("voidage", z, Values{0.5, 0.5}).ok());
  ASSERT_TRUE(writer.write_snapshot(2, 0.2, particles(3)).ok());
  ASSERT_TRUE(writer.finish(RunSummary{2.0, 20, "SUCCEEDED"}).ok());

  const Hdf5File file = open_results();
  EXPECT_EQ(file.read<std::int64_t>("/timeseries/contacts").value(), (Counts{0, 1, 2, 30}));
  EXPECT_EQ(file.read<std::int64_t>("/distributions/agglomerate_size/counts").value(),
            (Counts{0, 1, 1, 1, 2, 1, 9, 9}));
  EXPECT_EQ(file.dimensions("/profiles/voidage").value(), (Dims{4, 2}));
  EXPECT_EQ(file.dimensions("/snapshots/000002/position").value(), (Dims{3, 3}));
  EXPECT_EQ(file.read_attribute<std::string>("/", "status").value(), "SUCCEEDED");
}

TEST_F(ResultsWriterTest, ResumeBeyondWhatTheFileHoldsIsAnError) {
  {
    ResultsWriter writer = create();
    ASSERT_TRUE(writer.append_timeseries(row(0.0, 1)).ok());
  }
  const auto too_far = ResultsWriter::resume(dir_, 10, 0);
  ASSERT_FALSE(too_far.ok());
  EXPECT_NE(too_far.error().message.find("/timeseries/"), std::string::npos)
      << too_far.error().message;
  EXPECT_NE(too_far.error().message.find("10"), std::string::npos);
  EXPECT_FALSE(ResultsWriter::resume(dir_, -1, 0).ok());

  const fs::path elsewhere = dir_ / "elsewhere";
  const auto missing = ResultsWriter::resume(elsewhere, 0, 0);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find((elsewhere / "results.h5").string()), std::string::npos);
}

TEST_F(ResultsWriterTest, FramesSurviveAProcessThatDiesWithoutClosing) {
  // The default "fast" death test style forks, so the child writes into this test's dir_.
  EXPECT_EXIT(
      {
        auto writer = ResultsWriter::create(dir_, info());
        if (!writer.ok()) std::_Exit(1);
        for (int i = 0; i < 3; ++i) {
          if (!writer->append_timeseries(row(0.1 * i, i)).ok()) std::_Exit(2);
        }
        if (!writer->write_snapshot(0, 0.0, particles(3)).ok()) std::_Exit(3);
        std::_Exit(0);  // no finish, no close, no destructors
      },
      ::testing::ExitedWithCode(0), "");
  {
    const Hdf5File file = open_results();
    EXPECT_EQ(file.read<double>("/timeseries/time").value().size(), 3u);
    EXPECT_EQ(file.read<std::int64_t>("/timeseries/contacts").value(),
              (std::vector<std::int64_t>{0, 1, 2}));
    EXPECT_EQ(file.dimensions("/snapshots/000000/position").value(), (Dims{3, 3}));
    EXPECT_EQ(file.read_attribute<std::string>("/", "status").value(), "RUNNING");
  }

  // Such a file can be resumed.
  auto resumed = ResultsWriter::resume(dir_, 2, 1);
  ASSERT_TRUE(resumed.ok()) << resumed.error().to_string();
  ASSERT_TRUE(resumed->append_timeseries(row(0.2, 7)).ok());
  ASSERT_TRUE(resumed->finish(RunSummary{}).ok());
}

}  // namespace
