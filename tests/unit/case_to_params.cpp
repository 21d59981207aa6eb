// CaseSpec → CaseParams: the paper case, defaults, every range error at once, round trips.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "hotbed/case/case_json.h"
#include "hotbed/case/case_loader.h"
#include "hotbed/case/prepared_case.h"
#include "hotbed/case/to_params.h"

namespace hotbed::casefile {
namespace {

namespace fs = std::filesystem;

const fs::path kCases = fs::path(HOTBED_SOURCE_DIR) / "cases";

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const FieldError* find(const Error& e, const std::string& field) {
  const auto it = std::find_if(e.fields.begin(), e.fields.end(),
                               [&](const FieldError& f) { return f.field == field; });
  return it == e.fields.end() ? nullptr : &*it;
}

v1::CaseSpec json_case(const std::string& text) {
  auto spec = parse_case(text, CaseFormat::kJson);
  EXPECT_TRUE(spec) << spec.error().to_string();
  return spec ? *spec : v1::CaseSpec{};
}

TEST(CaseToParams, PaperCaseHasThePhysicsValues) {
  const auto prepared = prepare_case(kCases / "paper_110C.json");
  ASSERT_TRUE(prepared) << prepared.error().to_string();
  EXPECT_TRUE(prepared->warnings.empty())
      << prepared->warnings[0].field << ": " << prepared->warnings[0].message;
  const params::CaseParams& p = prepared->params;
  EXPECT_EQ(p.name, "paper_110C");
  ASSERT_EQ(p.materials.size(), 1u);
  EXPECT_DOUBLE_EQ(p.materials[0].density, 920.0);
  EXPECT_DOUBLE_EQ(p.materials[0].heat_capacity, 2010.0);
  EXPECT_DOUBLE_EQ(p.materials[0].tensile_strength, 30e6);
  EXPECT_DOUBLE_EQ(p.materials[0].surface_tension, 0.0275);
  EXPECT_DOUBLE_EQ(p.materials[0].softening_temperature, 368.15);
  EXPECT_DOUBLE_EQ(p.materials[0].activation_energy, 162.4e3);
  EXPECT_DOUBLE_EQ(p.materials[0].viscosity_prefactor, 9.18e-17);

  EXPECT_EQ(p.insertion.kind, params::InsertionKind::kRandom);
  ASSERT_EQ(p.insertion.species.size(), 2u);
  EXPECT_EQ(p.insertion.species[0].count, 2500);
  EXPECT_DOUBLE_EQ(p.insertion.species[0].diameter, 1.0e-3);
  EXPECT_EQ(p.insertion.species[1].count, 2500);
  EXPECT_DOUBLE_EQ(p.insertion.species[1].diameter, 0.8e-3);
  EXPECT_DOUBLE_EQ(p.insertion.species[1].temperature, 368.15);
  EXPECT_EQ(p.insertion.region_min, Vec3::Zero());
  EXPECT_EQ(p.insertion.region_max, Vec3(0.06, 0.001, 0.24));

  EXPECT_DOUBLE_EQ(p.geometry.width, 0.06);
  EXPECT_DOUBLE_EQ(p.geometry.thickness, 0.001);
  EXPECT_DOUBLE_EQ(p.geometry.height, 0.24);
  EXPECT_TRUE(p.geometry.walls.x_low && p.geometry.walls.x_high && p.geometry.walls.y_low &&
              p.geometry.walls.y_high && p.geometry.walls.bottom);

  EXPECT_DOUBLE_EQ(p.contact.normal_stiffness, 800.0);
  EXPECT_DOUBLE_EQ(p.contact.restitution, 0.9);
  EXPECT_DOUBLE_EQ(p.contact.friction, 0.3);
  EXPECT_DOUBLE_EQ(p.contact.tangential_stiffness_ratio, 2.0 / 7.0);
  EXPECT_DOUBLE_EQ(p.contact.tangential_damping_ratio, 0.5);

  EXPECT_TRUE(p.gravity.enabled);
  EXPECT_DOUBLE_EQ(p.gravity.acceleration.z(), -9.81);

  EXPECT_TRUE(p.gas.enabled);
  EXPECT_EQ(p.gas.properties, params::GasProperties::kTable);
  EXPECT_DOUBLE_EQ(p.gas.viscosity, 1.85e-5);
  EXPECT_DOUBLE_EQ(p.gas.conductivity, 0.029);
  EXPECT_DOUBLE_EQ(p.gas.heat_capacity, 1.8e3);
  EXPECT_DOUBLE_EQ(p.gas.inlet_superficial_velocity, 0.75);
  EXPECT_DOUBLE_EQ(p.gas.inlet_temperature, 383.15);
  EXPECT_EQ(p.gas.cells_x, 20);
  EXPECT_EQ(p.gas.cells_z, 80);
  EXPECT_EQ(p.gas.drag, params::DragModel::kGidaspow);

  EXPECT_TRUE(p.energy.enabled);
  EXPECT_EQ(p.energy.nusselt, params::NusseltModel::kRanzMarshall);
  EXPECT_TRUE(p.bridges.enabled);
  EXPECT_EQ(p.bridges.radius, params::BridgeRadius::kReduced);

  EXPECT_DOUBLE_EQ(p.numerics.dem_time_step, 5e-7);
  EXPECT_DOUBLE_EQ(p.numerics.cfd_time_step, 1e-4);
  EXPECT_DOUBLE_EQ(p.numerics.duration, 20.0);
  EXPECT_TRUE(p.settling.enabled);
  EXPECT_DOUBLE_EQ(p.settling.duration, 1.0);
}

TEST(CaseToParams, DemoAndValidationCasesAreClean) {
  const auto demo = prepare_case(kCases / "demo.json");
  ASSERT_TRUE(demo) << demo.error().to_string();
  EXPECT_TRUE(demo->warnings.empty());
  EXPECT_TRUE(demo->params.gas.enabled);  // the demo bed is fluidized after settling
  EXPECT_DOUBLE_EQ(demo->params.gas.inlet_superficial_velocity, 0.9);
  EXPECT_TRUE(demo->params.energy.enabled);  // hot gas: the spheres heat up and sinter
  EXPECT_TRUE(demo->params.bridges.enabled);
  EXPECT_DOUBLE_EQ(demo->params.gas.inlet_temperature, 403.15);
  EXPECT_EQ(demo->params.insertion.species[0].count + demo->params.insertion.species[1].count, 600);
  EXPECT_DOUBLE_EQ(demo->params.output.snapshot_interval, 0.025);

  const auto two = prepare_case(kCases / "validation/two_sphere_collision.json");
  ASSERT_TRUE(two) << two.error().to_string();
  EXPECT_TRUE(two->warnings.empty());
  const params::CaseParams& p = two->params;
  EXPECT_EQ(p.insertion.kind, params::InsertionKind::kExplicit);
  ASSERT_EQ(p.insertion.particles.size(), 2u);
  EXPECT_DOUBLE_EQ(p.insertion.particles[0].velocity.x(), 0.1);
  EXPECT_DOUBLE_EQ(p.insertion.particles[1].velocity.x(), -0.1);
  EXPECT_FALSE(p.gravity.enabled || p.gas.enabled || p.energy.enabled || p.bridges.enabled ||
               p.settling.enabled);
}

TEST(CaseToParams, AbsentFieldsTakeTheParamsDefaults) {
  const auto p = to_params(json_case(R"({"particles": {"species": [{"count": 4}]}})"), {});
  ASSERT_TRUE(p) << p.error().to_string();
  const params::CaseParams defaults;
  EXPECT_EQ(p->name, "case");
  EXPECT_EQ(p->seed, defaults.seed);
  EXPECT_EQ(p->materials.size(), 1u);
  EXPECT_DOUBLE_EQ(p->materials[0].density, defaults.materials[0].density);
  EXPECT_DOUBLE_EQ(p->insertion.species[0].diameter, params::SpeciesParams{}.diameter);
  EXPECT_DOUBLE_EQ(p->contact.restitution, defaults.contact.restitution);
  EXPECT_DOUBLE_EQ(p->gas.inlet_temperature, defaults.gas.inlet_temperature);
  EXPECT_DOUBLE_EQ(p->numerics.dem_time_step, defaults.numerics.dem_time_step);
  EXPECT_EQ(p->gas.cells_z, defaults.gas.cells_z);
  EXPECT_TRUE(p->geometry.walls.bottom);
  EXPECT_TRUE(p->energy.enabled);
  EXPECT_EQ(p->gas.inlet_velocity_ramp, 0.0);  // the full inlet at once, as before the ramp
  EXPECT_FALSE(to_spec(*p).gas().has_inlet_velocity_ramp_s());
}

TEST(CaseToParams, AnInletRampIsTakenAndWrittenBack) {
  const auto p = to_params(json_case(R"({"particles": {"species": [{"count": 4}]},
                                         "gas": {"inlet_velocity_ramp_s": 0.5}})"),
                           {});
  ASSERT_TRUE(p) << p.error().to_string();
  EXPECT_DOUBLE_EQ(p->gas.inlet_velocity_ramp, 0.5);
  EXPECT_DOUBLE_EQ(to_spec(*p).gas().inlet_velocity_ramp_s(), 0.5);
}

// The 3-D cases: their grid and plates are taken and written back; a grid one cell thick
// writes neither field, so its stored case (and hash) stays what it was.
TEST(CaseToParams, TheThreeDimensionalCasesKeepTheirGrid) {
  for (const char* name : {"bed3d_demo.json", "paper3d_110C.json"}) {
    const auto c = prepare_case(kCases / name);
    ASSERT_TRUE(c) << name << ": " << c.error().to_string();
    // paper3d_110C runs at the study's step, 4e-6 s (docs/paper.md §2), which the validator
    // advises against for the 0.8 mm pairs; nothing else is warned.
    const std::string allowed =
        std::string(name) == "paper3d_110C.json" ? "numerics.dem_time_step_s" : "";
    for (const FieldError& w : c->warnings) {
      EXPECT_EQ(w.field, allowed) << name << ": " << w.message;
    }
    EXPECT_GT(c->params.gas.cells_y, 1) << name;
    EXPECT_EQ(c->params.gas.front_back_walls, params::SideWallCondition::kNoSlip) << name;
    const v1::CaseSpec back = to_spec(c->params);
    EXPECT_EQ(back.gas().cells_y(), c->params.gas.cells_y) << name;
    EXPECT_EQ(back.gas().front_back_walls(), v1::SIDE_WALL_CONDITION_NO_SLIP) << name;
  }
  const auto demo = prepare_case(kCases / "demo.json");
  ASSERT_TRUE(demo);
  EXPECT_EQ(demo->params.gas.cells_y, 1);
  EXPECT_FALSE(to_spec(demo->params).gas().has_cells_y());
  const auto zero = to_params(json_case(R"({"particles": {"species": [{"count": 4}]},
                                            "gas": {"cells_y": 0, "front_back_walls": 9}})"),
                              {});
  ASSERT_FALSE(zero);
  EXPECT_TRUE(find(zero.error(), "gas.cells_y")) << zero.error().to_string();
  EXPECT_TRUE(find(zero.error(), "gas.front_back_walls")) << zero.error().to_string();
}

TEST(CaseToParams, WallFrictionFollowsFrictionUnlessSet) {
  const auto a = to_params(
      json_case(R"({"particles": {"species": [{"count": 4}]}, "contact": {"friction": 0}})"), {});
  ASSERT_TRUE(a) << a.error().to_string();
  EXPECT_DOUBLE_EQ(a->contact.wall_friction, 0.0);
  const auto b = to_params(json_case(R"({"particles": {"species": [{"count": 4}]},
                                         "contact": {"friction": 0, "wall_friction": 0.5}})"),
                           {});
  ASSERT_TRUE(b) << b.error().to_string();
  EXPECT_DOUBLE_EQ(b->contact.wall_friction, 0.5);
}

TEST(CaseToParams, ReportsEveryRangeErrorAtOnce) {
  const auto p = to_params(json_case(R"({
    "materials": [{"density_kg_per_m3": -920}],
    "particles": {"species": [{"count": -3, "diameter_m": 0}, {"count": 10}]},
    "geometry": {"width_m": 0},
    "contact": {"normal_stiffness_n_per_m": -800, "restitution": 1.7, "friction": -0.1},
    "gas": {"cells_x": 0, "voidage_floor": 1, "inlet_velocity_ramp_s": -0.5},
    "bridges": {"neck_cap": 0, "start_delay_s": -0.1},
    "numerics": {"duration_s": -1},
    "output": {"stats_interval_s": 0, "log_bins": 0}
  })"),
                           {});
  ASSERT_FALSE(p);
  const Error& e = p.error();
  EXPECT_TRUE(contains(e.to_string(), "\n  contact.restitution: must be in (0, 1], got 1.7"))
      << e.to_string();
  const char* fields[] = {"materials[0].density_kg_per_m3",
                          "particles.species[0].count",
                          "particles.species[0].diameter_m",
                          "geometry.width_m",
                          "contact.normal_stiffness_n_per_m",
                          "contact.restitution",
                          "contact.friction",
                          "gas.cells_x",
                          "gas.voidage_floor",
                          "gas.inlet_velocity_ramp_s",
                          "bridges.neck_cap",
                          "bridges.start_delay_s",
                          "numerics.duration_s",
                          "output.stats_interval_s",
                          "output.log_bins"};
  for (const char* f : fields) EXPECT_TRUE(find(e, f)) << f << " missing in " << e.to_string();
  EXPECT_EQ(e.fields.size(), std::size(fields)) << e.to_string();
  EXPECT_EQ(find(e, "contact.normal_stiffness_n_per_m")->message, "must be > 0, got -800");
  EXPECT_EQ(find(e, "particles.species[0].count")->message, "must be >= 0, got -3");
  EXPECT_EQ(find(e, "gas.voidage_floor")->message, "must be in (0, 1), got 1");
}

TEST(CaseToParams, IncludesTheValidatorsErrors) {
  const auto p = to_params(json_case(R"({
    "particles": {"species": [{"count": 10, "material": 3, "diameter_m": 0.002}]},
    "numerics": {"cfd_time_step_s": 1.2e-6},
    "agglomerates": {"glue_groups": [{"particle_indices": [0, 10]}]}
  })"),
                           {});
  ASSERT_FALSE(p);
  const Error& e = p.error();
  EXPECT_EQ(e.fields.size(), 4u) << e.to_string();
  EXPECT_TRUE(find(e, "particles.species[0].material"));
  EXPECT_TRUE(find(e, "particles.species[0].diameter_m"));
  EXPECT_TRUE(find(e, "numerics.cfd_time_step_s"));
  EXPECT_TRUE(find(e, "agglomerates.glue_groups[0].particle_indices[1]"));
}

TEST(CaseToParams, ParticleSourceIsInferredOrChecked) {
  const auto both = to_params(json_case(R"({"particles": {
    "species": [{"count": 1}],
    "explicit_particles": [{"position_m": {"x": 0.01, "y": 0.0005, "z": 0.01}}]}})"),
                              {});
  ASSERT_FALSE(both);
  EXPECT_TRUE(find(both.error(), "particles.source")) << both.error().to_string();

  const auto mixed = to_params(json_case(R"({"particles": {"source": "PARTICLE_SOURCE_EXPLICIT",
    "species": [{"count": 1}],
    "explicit_particles": [{"position_m": {"x": 0.01, "y": 0.0005, "z": 0.01}}]}})"),
                               {});
  ASSERT_FALSE(mixed);
  ASSERT_TRUE(find(mixed.error(), "particles.species"));
  EXPECT_EQ(find(mixed.error(), "particles.species")->message,
            "is not used with PARTICLE_SOURCE_EXPLICIT");

  const auto inferred = to_params(json_case(R"({"particles": {
    "explicit_particles": [{"position_m": {"x": 0.01, "y": 0.0005, "z": 0.01}}]}})"),
                                  {});
  ASSERT_TRUE(inferred) << inferred.error().to_string();
  EXPECT_EQ(inferred->insertion.kind, params::InsertionKind::kExplicit);
}

TEST(CaseToParams, UnknownEnumNumbersAreRefused) {
  const auto p =
      to_params(json_case(R"({"particles": {"species": [{"count": 1}]}, "gas": {"drag": 9}})"), {});
  ASSERT_FALSE(p);
  ASSERT_TRUE(find(p.error(), "gas.drag"));
  EXPECT_TRUE(contains(find(p.error(), "gas.drag")->message, "unknown value 9"));
}

TEST(CaseToParams, ParticleFilesResolveAgainstTheCaseFolder) {
  const fs::path dir = fs::temp_directory_path() / "hotbed_case_to_params_test";
  fs::create_directories(dir / "data");
  std::ofstream(dir / "data" / "bed.csv") << "x,y,z,d\n";
  const v1::CaseSpec spec = json_case(R"({"particles": {"file": {"path": "data/bed.csv"}}})");
  const auto p = to_params(spec, dir);
  ASSERT_TRUE(p) << p.error().to_string();
  EXPECT_EQ(p->insertion.kind, params::InsertionKind::kFile);
  EXPECT_EQ(fs::path(p->insertion.file), (dir / "data" / "bed.csv").lexically_normal());

  EXPECT_TRUE(contains(case_to_json(spec), "\"path\": \"data/bed.csv\""));

  const auto missing = to_params(spec, dir / "elsewhere");
  ASSERT_FALSE(missing);
  ASSERT_TRUE(find(missing.error(), "particles.file.path"));
  EXPECT_TRUE(contains(find(missing.error(), "particles.file.path")->message, "no such file"));
  fs::remove_all(dir);
}

TEST(CaseToParams, CaseJsonIsFullAndRoundTrips) {
  const auto spec = load_case(kCases / "demo.json");
  ASSERT_TRUE(spec);
  const std::string json = case_to_json(*spec);
  EXPECT_TRUE(contains(json, "\"initial_temperature_k\": 368.15")) << json;  // a default, filled
  EXPECT_TRUE(contains(json, "\"tangential_stiffness_ratio\""));
  EXPECT_TRUE(contains(json, "\"source\": \"PARTICLE_SOURCE_RANDOM\""));
  EXPECT_TRUE(contains(json, "\"seed\": 7,"));
  EXPECT_TRUE(contains(json, "\"acceleration_m_per_s2\": {\"x\": 0, \"y\": 0, \"z\": -9.81}"));
  const auto again = parse_case(json, CaseFormat::kJson, "stored");
  ASSERT_TRUE(again) << again.error().to_string();
  EXPECT_EQ(case_to_json(*again), json);
  const auto a = to_params(*spec, {});
  const auto b = to_params(*again, {});
  ASSERT_TRUE(a && b);
  EXPECT_EQ(to_spec(*a).SerializeAsString(), to_spec(*b).SerializeAsString());
}

TEST(CaseToParams, CaseJsonKeepsLargeSeedsAndTinyNumbersExact) {
  v1::CaseSpec spec = json_case(R"({"seed": "18446744073709551615",
                                    "particles": {"species": [{"count": 1}]},
                                    "numerics": {"dem_time_step_s": 3.0000000000000004e-7}})");
  const auto again = parse_case(case_to_json(spec), CaseFormat::kJson);
  ASSERT_TRUE(again) << again.error().to_string();
  EXPECT_EQ(again->seed(), 18446744073709551615ull);
  EXPECT_EQ(again->numerics().dem_time_step_s(), 3.0000000000000004e-7);
}

TEST(CaseToParams, PrepareAppliesOverridesBeforeConverting) {
  const auto p = prepare_case(kCases / "demo.json",
                              {"particles.species[0].count=50", "contact.restitution=1.5"});
  ASSERT_FALSE(p);
  EXPECT_EQ(p.error().to_string(),
            "invalid case: 1 problem\n  contact.restitution: must be in (0, 1], got 1.5");
  const auto q = prepare_case(kCases / "demo.json", {"particles.species[0].count=50"});
  ASSERT_TRUE(q) << q.error().to_string();
  EXPECT_EQ(q->params.insertion.species[0].count, 50);
  EXPECT_EQ(q->spec.particles().species(0).count(), 50);
}

// Values that would only fail mid-run as non-finite fields, or wrap a step counter, are refused
// with their field (they were accepted once: the malformed-case corpus in tests/reliability).
TEST(CaseToParams, AbsurdMagnitudesAreRefusedNamingTheField) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"geometry": {"height_m": 1e300}})", "geometry.height_m"},
      {R"({"contact": {"tangential_damping_ratio": 1e300}})", "contact.tangential_damping_ratio"},
      {R"({"gravity": {"acceleration_m_per_s2": {"x": 1e300, "y": 0, "z": -9.81}}})",
       "gravity.acceleration_m_per_s2.x"},
      {R"({"gas": {"density_kg_per_m3": 1e300}})", "gas.density_kg_per_m3"},
      {R"({"gas": {"molar_mass_kg_per_mol": 1e300}})", "gas.molar_mass_kg_per_mol"},
      {R"({"numerics": {"duration_s": 1e300}})", "numerics.duration_s"},
  };
  for (const auto& [text, field] : cases) {
    const auto p = to_params(json_case(text), {});
    ASSERT_FALSE(p.ok()) << text;
    EXPECT_TRUE(find(p.error(), field)) << text << ": " << p.error().to_string();
  }
}

// Text that protobuf cannot send is refused by the converter, naming the field.
TEST(CaseToParams, StringsThatAreNotUtf8AreRefusedNamingTheField) {
  v1::CaseSpec spec;
  spec.set_name("bed \xff");
  const auto p = to_params(spec, {});
  ASSERT_FALSE(p.ok());
  const FieldError* f = find(p.error(), "name");
  ASSERT_TRUE(f) << p.error().to_string();
  EXPECT_TRUE(contains(f->message, "not UTF-8 text (byte 4")) << f->message;
}

}  // namespace
}  // namespace hotbed::casefile
