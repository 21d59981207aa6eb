// `--set path=value` overrides on loaded cases.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "hotbed/case/case_loader.h"
#include "hotbed/case/overrides.h"

namespace hotbed::casefile {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

v1::CaseSpec paper() {
  auto spec = load_case(std::filesystem::path(HOTBED_SOURCE_DIR) / "cases/paper_110C.json");
  EXPECT_TRUE(spec) << spec.error().to_string();
  return spec ? *spec : v1::CaseSpec{};
}

TEST(CaseOverrides, SetsNestedScalars) {
  v1::CaseSpec spec = paper();
  const Status s = apply_overrides(
      spec, {"gas.inlet_temperature_k=393.15", "contact.restitution = 0.8", "gravity.enabled=false",
             "name=sweep 120C", "seed=\"12345678901234567890\""});
  ASSERT_TRUE(s) << s.error().to_string();
  EXPECT_DOUBLE_EQ(spec.gas().inlet_temperature_k(), 393.15);
  EXPECT_DOUBLE_EQ(spec.contact().restitution(), 0.8);
  EXPECT_FALSE(spec.gravity().enabled());
  EXPECT_EQ(spec.name(), "sweep 120C");
  EXPECT_EQ(spec.seed(), 12345678901234567890ull);
}

TEST(CaseOverrides, SetsAndAppendsListElements) {
  v1::CaseSpec spec = paper();
  const Status s = apply_overrides(
      spec, {"particles.species[1].count=100", "particles.species[2].diameter_m=5e-4",
             "particles.species[2].count=7"});
  ASSERT_TRUE(s) << s.error().to_string();
  ASSERT_EQ(spec.particles().species_size(), 3);
  EXPECT_EQ(spec.particles().species(0).count(), 2500);
  EXPECT_EQ(spec.particles().species(1).count(), 100);
  EXPECT_DOUBLE_EQ(spec.particles().species(2).diameter_m(), 5e-4);
  EXPECT_EQ(spec.particles().species(2).count(), 7);
}

TEST(CaseOverrides, SetsEnumsByFullOrShortName) {
  v1::CaseSpec spec = paper();
  ASSERT_TRUE(apply_override(spec, "gas.drag=DRAG_MODEL_HUILIN_GIDASPOW"));
  EXPECT_EQ(spec.gas().drag(), v1::DRAG_MODEL_HUILIN_GIDASPOW);
  ASSERT_TRUE(apply_override(spec, "energy.nusselt=gunn"));
  EXPECT_EQ(spec.energy().nusselt(), v1::NUSSELT_MODEL_GUNN);
  ASSERT_TRUE(apply_override(spec, "bridges.judgement=\"BRIDGE_JUDGEMENT_CONTINUOUS\""));
  EXPECT_EQ(spec.bridges().judgement(), v1::BRIDGE_JUDGEMENT_CONTINUOUS);
}

TEST(CaseOverrides, TakesJsonForMessagesAndLists) {
  v1::CaseSpec spec = paper();
  const Status s = apply_overrides(
      spec,
      {R"(agglomerates.glue_groups=[{"particle_indices": [0, 1]}, {"particle_indices": [2,3,4]}])",
       R"(gravity.acceleration_m_per_s2={"z": -1.62})",
       "agglomerates.glue_groups[1].particle_indices[3]=9"});
  ASSERT_TRUE(s) << s.error().to_string();
  ASSERT_EQ(spec.agglomerates().glue_groups_size(), 2);
  EXPECT_EQ(spec.agglomerates().glue_groups(1).particle_indices_size(), 4);
  EXPECT_EQ(spec.agglomerates().glue_groups(1).particle_indices(3), 9);
  EXPECT_DOUBLE_EQ(spec.gravity().acceleration_m_per_s2().z(), -1.62);
  EXPECT_DOUBLE_EQ(spec.gravity().acceleration_m_per_s2().x(), 0.0);
}

TEST(CaseOverrides, NullRestoresTheDefault) {
  v1::CaseSpec spec = paper();
  ASSERT_TRUE(spec.numerics().has_duration_s());
  ASSERT_TRUE(apply_override(spec, "numerics.duration_s=null"));
  EXPECT_FALSE(spec.numerics().has_duration_s());
}

TEST(CaseOverrides, AcceptsJsonNamesInPaths) {
  v1::CaseSpec spec = paper();
  ASSERT_TRUE(apply_override(spec, "gas.inletTemperatureK=400"));
  EXPECT_DOUBLE_EQ(spec.gas().inlet_temperature_k(), 400.0);
}

TEST(CaseOverrides, BadPathNamesThePathAndTheOverride) {
  v1::CaseSpec spec = paper();
  const Status s = apply_override(spec, "gas.inlet_temprature_k=393.15");
  ASSERT_FALSE(s);
  ASSERT_EQ(s.error().fields.size(), 1u);
  const FieldError& f = s.error().fields[0];
  EXPECT_EQ(f.field, "gas.inlet_temprature_k");
  EXPECT_EQ(f.message,
            "'gas.inlet_temprature_k=393.15': gas has no field 'inlet_temprature_k'; did you "
            "mean 'inlet_temperature_k'?");
}

TEST(CaseOverrides, BadValueNamesThePathAndTheValue) {
  v1::CaseSpec spec = paper();
  const Status s = apply_override(spec, "gas.inlet_temperature_k=hot");
  ASSERT_FALSE(s);
  ASSERT_EQ(s.error().fields.size(), 1u);
  EXPECT_EQ(s.error().fields[0].field, "gas.inlet_temperature_k");
  EXPECT_EQ(s.error().fields[0].message,
            "'gas.inlet_temperature_k=hot': expected a number, got \"hot\"");
}

TEST(CaseOverrides, ReportsEveryBadOverrideAndChangesNothing) {
  v1::CaseSpec spec = paper();
  const std::string before = spec.SerializeAsString();
  const Status s = apply_overrides(spec, {
                                             "gas.inlet_temperature_k=400",   // fine
                                             "gas.drag=FAST",                 // unknown enum
                                             "particles.species[5].count=1",  // out of range
                                             "gas.cells_x=1e12",              // int32 range
                                             "gas.enabled=maybe",             // not a bool
                                             "gas[0].enabled=true",           // not a list
                                             "particles.species.count=1",     // needs an index
                                             "contact.restitution.x=1",       // not a message
                                             "no_equals_sign",                // not path=value
                                             "bad..path=1",                   // malformed path
                                         });
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().fields.size(), 9u) << s.error().to_string();
  EXPECT_EQ(spec.SerializeAsString(), before);
  const std::string all = s.error().to_string();
  EXPECT_TRUE(contains(all, "gas.drag: 'gas.drag=FAST': unknown value \"FAST\""));
  EXPECT_TRUE(contains(all, "index 5 is out of range: particles.species has 2 elements"));
  EXPECT_TRUE(contains(all, "gas.cells_x: 'gas.cells_x=1e12': must be an integer in"));
  EXPECT_TRUE(contains(all, "'gas.enabled=maybe': expected true or false"));
  EXPECT_TRUE(contains(all, "gas is not a list"));
  EXPECT_TRUE(contains(all, "particles.species is a list; pick an element"));
  EXPECT_TRUE(contains(all, "contact.restitution is a value and has no fields"));
  EXPECT_TRUE(contains(all, "must be path=value"));
}

TEST(CaseOverrides, ApplyToTextFormatCases) {
  auto spec = parse_case("particles { species { count: 5 } }", CaseFormat::kText);
  ASSERT_TRUE(spec) << spec.error().to_string();
  ASSERT_TRUE(apply_overrides(*spec, {"particles.species[0].count=6", "settling.enabled=false"}));
  EXPECT_EQ(spec->particles().species(0).count(), 6);
  EXPECT_FALSE(spec->settling().enabled());
}

}  // namespace
}  // namespace hotbed::casefile
