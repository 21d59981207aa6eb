// Reading cases: JSON and text format, unknown fields and mistyped values reported together.

#include "hotbed/case/case_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

namespace hotbed::casefile {
namespace {

const FieldError* find(const Error& e, const std::string& field) {
  const auto it = std::find_if(e.fields.begin(), e.fields.end(),
                               [&](const FieldError& f) { return f.field == field; });
  return it == e.fields.end() ? nullptr : &*it;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(CaseLoader, JsonAcceptsProtoAndJsonFieldNames) {
  const auto spec = parse_case(R"({
    "name": "small",
    "seed": 42,
    "particles": {"species": [{"count": 10, "diameterM": 0.001}]},
    "gas": {"inlet_temperature_k": 393.15, "drag": "DRAG_MODEL_HUILIN_GIDASPOW"},
    "gravity": {"enabled": false}
  })",
                               CaseFormat::kJson);
  ASSERT_TRUE(spec) << spec.error().to_string();
  EXPECT_EQ(spec->name(), "small");
  EXPECT_EQ(spec->seed(), 42u);
  ASSERT_EQ(spec->particles().species_size(), 1);
  EXPECT_EQ(spec->particles().species(0).count(), 10);
  EXPECT_DOUBLE_EQ(spec->particles().species(0).diameter_m(), 0.001);
  EXPECT_DOUBLE_EQ(spec->gas().inlet_temperature_k(), 393.15);
  EXPECT_EQ(spec->gas().drag(), v1::DRAG_MODEL_HUILIN_GIDASPOW);
  EXPECT_TRUE(spec->gravity().has_enabled());
  EXPECT_FALSE(spec->gravity().enabled());
  EXPECT_FALSE(spec->contact().has_restitution());
}

TEST(CaseLoader, TextFormatLoads) {
  const auto spec = parse_case(R"(
    name: "small"  # a comment
    particles {
      species { count: 10 diameter_m: 1e-3 }
      species: { count: 20, diameter_m: 0.8e-3 }
    }
    gas < inlet_temperature_k: 393.15 drag: DRAG_MODEL_GIDASPOW >
    agglomerates { glue_groups { particle_indices: [0, 1, 2] } }
  )",
                               CaseFormat::kText);
  ASSERT_TRUE(spec) << spec.error().to_string();
  EXPECT_EQ(spec->particles().species_size(), 2);
  EXPECT_EQ(spec->particles().species(1).count(), 20);
  EXPECT_DOUBLE_EQ(spec->gas().inlet_temperature_k(), 393.15);
  EXPECT_EQ(spec->agglomerates().glue_groups(0).particle_indices_size(), 3);
}

TEST(CaseLoader, JsonReportsEveryUnknownFieldWithItsPath) {
  const auto spec = parse_case(R"({
  "name": "x",
  "colour": "red",
  "particles": {
    "species": [
      {"count": 1},
      {"cuont": 100, "diameter_m": 0.001}
    ]
  },
  "gas": {"inlet_temp": 393.15, "enabled": true}
})",
                               CaseFormat::kJson, "bad.json");
  ASSERT_FALSE(spec);
  const Error& e = spec.error();
  EXPECT_EQ(e.fields.size(), 3u) << e.to_string();
  EXPECT_TRUE(contains(e.message, "bad.json"));
  ASSERT_TRUE(find(e, "colour"));
  const FieldError* cuont = find(e, "particles.species[1].cuont");
  ASSERT_TRUE(cuont) << e.to_string();
  EXPECT_EQ(cuont->message, "unknown field; did you mean 'count'? (line 7, column 8)");
  ASSERT_TRUE(find(e, "gas.inlet_temp"));
  EXPECT_TRUE(contains(find(e, "gas.inlet_temp")->message, "inlet_temperature_k"));
}

TEST(CaseLoader, TextReportsEveryUnknownFieldWithItsPath) {
  const auto spec = parse_case(R"(name: "x"
colour: "red"
particles {
  species { count: 1 }
  species { cuont: 100 diameter_m: 0.001 }
}
gas { inlet_temp: 393.15 walls { x_low: false } }
)",
                               CaseFormat::kText);
  ASSERT_FALSE(spec);
  const Error& e = spec.error();
  EXPECT_EQ(e.fields.size(), 4u) << e.to_string();
  ASSERT_TRUE(find(e, "colour"));
  const FieldError* cuont = find(e, "particles.species[1].cuont");
  ASSERT_TRUE(cuont) << e.to_string();
  EXPECT_EQ(cuont->message, "unknown field; did you mean 'count'? (line 5, column 13)");
  EXPECT_TRUE(find(e, "gas.inlet_temp"));
  EXPECT_TRUE(find(e, "gas.walls"));
}

TEST(CaseLoader, JsonReportsEveryMistypedValue) {
  const auto spec = parse_case(R"({
    "seed": -1,
    "particles": {"species": {"count": 1}},
    "gas": {"cells_x": 2.5, "enabled": "yes", "drag": "FAST", "inlet_temperature_k": "hot"},
    "agglomerates": {"glue_groups": [{"particle_indices": [0, null]}]}
  })",
                               CaseFormat::kJson);
  ASSERT_FALSE(spec);
  const Error& e = spec.error();
  EXPECT_EQ(e.fields.size(), 7u) << e.to_string();
  EXPECT_TRUE(contains(find(e, "seed")->message, "must be an integer in [0, "));
  EXPECT_TRUE(contains(find(e, "particles.species")->message, "expected a list, got an object"));
  EXPECT_TRUE(contains(find(e, "gas.cells_x")->message, "expected an integer, got 2.5"));
  EXPECT_TRUE(contains(find(e, "gas.enabled")->message, "expected true or false"));
  EXPECT_TRUE(contains(find(e, "gas.drag")->message, "unknown value \"FAST\"; expected one of "));
  EXPECT_TRUE(contains(find(e, "gas.inlet_temperature_k")->message, "expected a number"));
  EXPECT_TRUE(find(e, "agglomerates.glue_groups[0].particle_indices[1]"));
}

TEST(CaseLoader, TextReportsEveryMistypedValue) {
  const auto spec = parse_case(R"(
    gas { cells_x: 2.5 enabled: yes drag: FAST inlet_temperature_k: "hot" }
    particles { species { count: 3000000000 } }
  )",
                               CaseFormat::kText);
  ASSERT_FALSE(spec);
  const Error& e = spec.error();
  EXPECT_EQ(e.fields.size(), 5u) << e.to_string();
  EXPECT_TRUE(contains(find(e, "gas.cells_x")->message, "expected an integer, got 2.5"));
  EXPECT_TRUE(contains(find(e, "gas.enabled")->message, "expected true or false, got yes"));
  EXPECT_TRUE(contains(find(e, "gas.drag")->message, "unknown value FAST"));
  EXPECT_TRUE(find(e, "gas.inlet_temperature_k"));
  EXPECT_TRUE(contains(find(e, "particles.species[0].count")->message, "must be an integer in"));
}

TEST(CaseLoader, SyntaxErrorsNameTheLine) {
  const auto json =
      parse_case("{\n  \"name\": \"x\",\n  \"seed\": 1,,\n}", CaseFormat::kJson, "c.json");
  ASSERT_FALSE(json);
  EXPECT_TRUE(contains(json.error().message, "c.json: not valid JSON: line 3, column 13"))
      << json.error().message;

  const auto text =
      parse_case("name: \"x\"\nparticles {\n  species { count: 1 \n", CaseFormat::kText, "c.txtpb");
  ASSERT_FALSE(text);
  EXPECT_TRUE(contains(text.error().message, "c.txtpb: not valid text format: line 4"))
      << text.error().message;

  const auto top = parse_case("[1, 2]", CaseFormat::kJson);
  ASSERT_FALSE(top);
  EXPECT_TRUE(contains(top.error().message, "must be a JSON object"));
}

TEST(CaseLoader, FormatComesFromTheExtension) {
  EXPECT_EQ(*case_format("a/b.json"), CaseFormat::kJson);
  EXPECT_EQ(*case_format("b.textproto"), CaseFormat::kText);
  EXPECT_EQ(*case_format("b.txtpb"), CaseFormat::kText);
  EXPECT_EQ(*case_format("b.PBTXT"), CaseFormat::kText);
  const auto yaml = case_format("b.yaml");
  ASSERT_FALSE(yaml);
  EXPECT_TRUE(contains(yaml.error().message, "'.yaml'"));
}

TEST(CaseLoader, LoadsFilesAndNamesMissingOnes) {
  const auto missing = load_case("/nonexistent/case.json");
  ASSERT_FALSE(missing);
  EXPECT_TRUE(contains(missing.error().message, "no such case file"));

  const auto dir = std::filesystem::temp_directory_path() / "hotbed_case_loader_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "tiny.textproto";
  std::ofstream(file) << "name: \"tiny\"\nseed: 3\n";
  const auto spec = load_case(file);
  ASSERT_TRUE(spec) << spec.error().to_string();
  EXPECT_EQ(spec->name(), "tiny");
  EXPECT_EQ(spec->seed(), 3u);
  std::filesystem::remove_all(dir);
}

TEST(CaseLoader, ShippedCasesLoad) {
  for (const char* name :
       {"cases/paper_110C.json", "cases/demo.json", "cases/validation/two_sphere_collision.json"}) {
    const auto spec = load_case(std::filesystem::path(HOTBED_SOURCE_DIR) / name);
    EXPECT_TRUE(spec) << name << ": " << spec.error().to_string();
  }
}

}  // namespace
}  // namespace hotbed::casefile
