// Cross-field validation: time step against the collision time, CFD step, fit, indices.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "hotbed/core/constants.h"
#include "hotbed/params/validate.h"

namespace hotbed::params {
namespace {

const FieldError* find(const std::vector<FieldError>& list, const std::string& field) {
  const auto it =
      std::find_if(list.begin(), list.end(), [&](const FieldError& f) { return f.field == field; });
  return it == list.end() ? nullptr : &*it;
}

std::string dump(const ValidationReport& r) {
  std::string s;
  for (const auto& e : r.errors) s += "error " + e.field + ": " + e.message + "\n";
  for (const auto& w : r.warnings) s += "warning " + w.field + ": " + w.message + "\n";
  return s;
}

double sphere_mass(double d) { return 920.0 * kPi * d * d * d / 6.0; }

// Closed form of PHYSICS.md §2 for kn = 800 N/m, e = 0.9.
double contact_time(double m_eff) {
  const double omega0 = std::sqrt(800.0 / m_eff);
  const double zeta =
      std::abs(std::log(0.9)) / std::sqrt(kPi * kPi + std::log(0.9) * std::log(0.9));
  return kPi / (omega0 * std::sqrt(1.0 - zeta * zeta));
}

// The paper bed: 2500 × 1.0 mm + 2500 × 0.8 mm, every default.
CaseParams paper() {
  CaseParams p;
  p.insertion.species = {SpeciesParams{2500, 1.0e-3, 0, 368.15},
                         SpeciesParams{2500, 0.8e-3, 0, 368.15}};
  return p;
}

CaseParams one_size(double d) {
  CaseParams p;
  p.insertion.species = {SpeciesParams{100, d, 0, 368.15}};
  return p;
}

TEST(ParamsValidate, CollisionTimesMatchPhysicsMd) {
  const double m1 = sphere_mass(1.0e-3);
  const double m08 = sphere_mass(0.8e-3);
  EXPECT_NEAR(m1, 4.817e-7, 1e-10);
  EXPECT_NEAR(collision_time(800, 0.9, 0.5 * m1).duration, 5.45e-5, 0.01e-5);
  EXPECT_NEAR(collision_time(800, 0.9, 0.5 * m08).duration, 3.90e-5, 0.01e-5);
  EXPECT_NEAR(collision_time(800, 0.9, m1).duration, 7.71e-5, 0.01e-5);
  EXPECT_NEAR(collision_time(800, 0.9, m1).damping_ratio, 0.0335, 0.0001);
  EXPECT_DOUBLE_EQ(collision_time(800, 0.9, 0.5 * m1).duration, contact_time(0.5 * m1));
  EXPECT_DOUBLE_EQ(collision_time(800, 1.0, m1).damping_ratio, 0.0);
}

TEST(ParamsValidate, PaperCaseIsClean) {
  const ValidationReport r = validate(paper());
  EXPECT_TRUE(r.ok()) << dump(r);
  EXPECT_TRUE(r.warnings.empty()) << dump(r);
}

TEST(ParamsValidate, WarnsWithFewerThanTwentyStepsPerCollision) {
  const double tc = contact_time(0.5 * sphere_mass(1.0e-3));  // 1–1 mm pair: 5.45e-5 s
  ASSERT_NEAR(tc, 5.45e-5, 0.01e-5);
  CaseParams p = one_size(1.0e-3);

  p.numerics.dem_time_step = 0.99 * tc / 20.0;
  p.numerics.cfd_time_step = 100 * p.numerics.dem_time_step;
  ValidationReport r = validate(p);
  EXPECT_TRUE(r.ok()) << dump(r);
  EXPECT_FALSE(find(r.warnings, "numerics.dem_time_step_s")) << dump(r);

  p.numerics.dem_time_step = 1.01 * tc / 20.0;
  p.numerics.cfd_time_step = 100 * p.numerics.dem_time_step;
  r = validate(p);
  const FieldError* w = find(r.warnings, "numerics.dem_time_step_s");
  ASSERT_TRUE(w) << dump(r);
  EXPECT_NE(w->message.find("two 1 mm spheres"), std::string::npos) << w->message;
  EXPECT_FALSE(find(r.errors, "numerics.dem_time_step_s")) << dump(r);
}

TEST(ParamsValidate, RefusesAboveTheStabilityLimit) {
  const double m_eff = 0.5 * sphere_mass(1.0e-3);
  const double limit = 2.0 / std::sqrt(800.0 / m_eff);
  CaseParams p = one_size(1.0e-3);

  p.numerics.dem_time_step = 0.99 * limit;
  p.numerics.cfd_time_step = 100 * p.numerics.dem_time_step;
  ValidationReport r = validate(p);
  EXPECT_FALSE(find(r.errors, "numerics.dem_time_step_s")) << dump(r);
  EXPECT_TRUE(find(r.warnings, "numerics.dem_time_step_s")) << dump(r);

  p.numerics.dem_time_step = 1.01 * limit;
  p.numerics.cfd_time_step = 100 * p.numerics.dem_time_step;
  r = validate(p);
  const FieldError* e = find(r.errors, "numerics.dem_time_step_s");
  ASSERT_TRUE(e) << dump(r);
  EXPECT_EQ(e->message.rfind("must be at most the stability limit 2/ω0 = ", 0), 0u) << e->message;
}

TEST(ParamsValidate, TheLightestPairSetsTheLimit) {
  // With 0.8 mm spheres present, 1.0 mm spheres' 5.45e-5 s is not the shortest collision.
  const double tc_small = contact_time(0.5 * sphere_mass(0.8e-3));
  CaseParams p = paper();
  p.numerics.dem_time_step = 1.01 * tc_small / 20.0;
  p.numerics.cfd_time_step = 200 * p.numerics.dem_time_step;
  ValidationReport r = validate(p);
  ASSERT_TRUE(find(r.warnings, "numerics.dem_time_step_s")) << dump(r);

  // A single sphere only meets walls: m* = m.
  CaseParams single = one_size(1.0e-3);
  single.insertion.species[0].count = 1;
  single.numerics.dem_time_step = 0.99 * contact_time(sphere_mass(1.0e-3)) / 20.0;
  single.numerics.cfd_time_step = 100 * single.numerics.dem_time_step;
  r = validate(single);
  EXPECT_FALSE(find(r.warnings, "numerics.dem_time_step_s")) << dump(r);
}

TEST(ParamsValidate, CfdStepIsAWholeNumberOfDemSteps) {
  CaseParams p = paper();
  p.numerics.cfd_time_step = 1e-4;
  EXPECT_TRUE(validate(p).ok());
  p.numerics.cfd_time_step = 1.2e-6;
  const ValidationReport r = validate(p);
  const FieldError* e = find(r.errors, "numerics.cfd_time_step_s");
  ASSERT_TRUE(e) << dump(r);
  EXPECT_EQ(e->message,
            "must be a whole multiple of numerics.dem_time_step_s = 5e-07 s, got 1.2e-06 (2.4 DEM "
            "steps)");
}

TEST(ParamsValidate, ParticlesMustFitTheBed) {
  CaseParams p = one_size(1.0e-3);  // exactly the thickness: allowed
  EXPECT_TRUE(validate(p).ok()) << dump(validate(p));
  p.insertion.species[0].diameter = 1.2e-3;
  const ValidationReport r = validate(p);
  const FieldError* e = find(r.errors, "particles.species[0].diameter_m");
  ASSERT_TRUE(e) << dump(r);
  EXPECT_EQ(e->message,
            "must be at most the bed thickness geometry.thickness_m = 0.001 m, got 0.0012");
}

TEST(ParamsValidate, InsertionRegionMustLieInTheBed) {
  CaseParams p = paper();
  p.insertion.region_min = Vec3(-0.01, 0.0, 0.0);
  p.insertion.region_max = Vec3(0.06, 0.001, 0.3);
  ValidationReport r = validate(p);
  ASSERT_TRUE(find(r.errors, "particles.region.min_m.x")) << dump(r);
  EXPECT_EQ(find(r.errors, "particles.region.max_m.z")->message,
            "must be in [0, 0.24] (inside the bed), got 0.3");

  p.insertion.region_min = Vec3(0.0, 0.0, 0.1);
  p.insertion.region_max = Vec3(0.06, 0.001, 0.05);
  r = validate(p);
  ASSERT_TRUE(find(r.errors, "particles.region.max_m.z")) << dump(r);

  // The lower sixth of the bed is too small for 5000 spheres: a warning, then an error.
  p.insertion.region_min = Vec3::Zero();
  p.insertion.region_max = Vec3(0.06, 0.001, 0.08);
  r = validate(p);
  EXPECT_TRUE(r.ok()) << dump(r);
  EXPECT_TRUE(find(r.warnings, "particles.species")) << dump(r);
  p.insertion.region_max = Vec3(0.06, 0.001, 0.02);
  EXPECT_TRUE(find(validate(p).errors, "particles.species"));
}

TEST(ParamsValidate, CountsAndMaterialsAreChecked) {
  CaseParams p = paper();
  p.insertion.species[0].count = -1;
  p.insertion.species[1].material = 2;
  ValidationReport r = validate(p);
  EXPECT_EQ(find(r.errors, "particles.species[0].count")->message, "must be >= 0, got -1");
  EXPECT_EQ(find(r.errors, "particles.species[1].material")->message,
            "must be a material index in [0, 0], got 2");

  CaseParams empty;
  r = validate(empty);
  ASSERT_TRUE(find(r.errors, "particles.species")) << dump(r);

  CaseParams no_list;
  no_list.insertion.kind = InsertionKind::kExplicit;
  EXPECT_TRUE(find(validate(no_list).errors, "particles.explicit_particles"));
}

TEST(ParamsValidate, GlueGroupsReferenceDistinctExistingParticles) {
  CaseParams p = one_size(1.0e-3);  // 100 particles
  p.agglomerates.glue_groups = {{0, 1}, {2}, {3, 4, 3}, {5, 1}, {6, 100}, {-1, 7}};
  const ValidationReport r = validate(p);
  EXPECT_EQ(r.errors.size(), 5u) << dump(r);
  EXPECT_EQ(find(r.errors, "agglomerates.glue_groups[1].particle_indices")->message,
            "must list at least 2 particles, got 1");
  EXPECT_EQ(find(r.errors, "agglomerates.glue_groups[2].particle_indices[2]")->message,
            "lists particle 3 twice");
  EXPECT_EQ(find(r.errors, "agglomerates.glue_groups[3].particle_indices[1]")->message,
            "particle 1 is already in agglomerates.glue_groups[0]");
  EXPECT_EQ(find(r.errors, "agglomerates.glue_groups[4].particle_indices[1]")->message,
            "must be a particle index in [0, 99], got 100");
  EXPECT_EQ(find(r.errors, "agglomerates.glue_groups[5].particle_indices[0]")->message,
            "must be >= 0, got -1");
}

TEST(ParamsValidate, IntervalsAndDurationsAreNotNegative) {
  CaseParams p = paper();
  p.numerics.duration = -1.0;
  p.settling.duration = -0.5;
  p.output.snapshot_interval = -0.1;
  p.output.checkpoint_interval = -0.1;
  const ValidationReport r = validate(p);
  EXPECT_EQ(r.errors.size(), 4u) << dump(r);
  EXPECT_EQ(find(r.errors, "settling.duration_s")->message, "must be >= 0, got -0.5");
}

TEST(ParamsValidate, ExplicitParticlesStartInsideTheBed) {
  CaseParams p;
  p.insertion.kind = InsertionKind::kExplicit;
  ExplicitParticle a;
  a.position = Vec3(0.01, 0.0005, 0.0002);  // sticks 0.3 mm into the distributor
  ExplicitParticle b;
  b.position = Vec3(0.07, 0.0005, 0.01);  // beyond the side wall
  p.insertion.particles = {a, b};
  const ValidationReport r = validate(p);
  EXPECT_EQ(find(r.errors, "particles.explicit_particles[1].position_m.x")->message,
            "must be in [0, 0.06] (inside the bed), got 0.07");
  // The overlap with the distributor is refused where the spheres are built
  // (particles/placement_check.h, tested in unit/particles_insertion), not merely warned here.
  EXPECT_FALSE(find(r.warnings, "particles.explicit_particles[0].position_m")) << dump(r);
}

TEST(ParamsValidate, PartsThatCanDoNothingAreWarned) {
  CaseParams p = paper();
  p.gas.enabled = false;
  p.gravity.enabled = false;
  const ValidationReport r = validate(p);
  EXPECT_TRUE(find(r.warnings, "energy.enabled")) << dump(r);
  EXPECT_TRUE(find(r.warnings, "settling.enabled")) << dump(r);

  CaseParams fine = paper();
  fine.gas.cells_x = 40;  // 1.5 mm cells for 1 mm spheres
  EXPECT_TRUE(find(validate(fine).warnings, "gas.cells_x"));
}

// Contact conduction is not implemented: a case that asks for it is refused, not run without it.
TEST(ParamsValidate, ContactConductionIsRefused) {
  CaseParams p = paper();
  p.energy.contact_conduction = true;
  const ValidationReport r = validate(p);
  const FieldError* e = find(r.errors, "energy.contact_conduction");
  ASSERT_NE(e, nullptr) << dump(r);
  EXPECT_NE(e->message.find("not implemented"), std::string::npos) << e->message;
  EXPECT_NE(e->message.find("got true"), std::string::npos) << e->message;
  EXPECT_TRUE(validate(paper()).errors.empty()) << dump(validate(paper()));
}

// A grid more than one cell thick refuses cells under 1.5 diameters, naming the direction's
// field; one cell thick, small cells are only warned (the paper's grid keeps running).
TEST(ParamsValidate, AThreeDimensionalGridRefusesCellsSmallerThanTheSpheres) {
  CaseParams p = paper();
  p.geometry.thickness = 0.01;
  p.gas.cells_y = 3;  // 3.3 mm through the thickness, 3 mm across and up: fine
  EXPECT_TRUE(validate(p).errors.empty()) << dump(validate(p));

  CaseParams thin = p;
  thin.gas.cells_y = 8;  // 1.25 mm for 1 mm spheres
  const FieldError* e = find(validate(thin).errors, "gas.cells_y");
  ASSERT_NE(e, nullptr) << dump(validate(thin));
  EXPECT_NE(e->message.find("got 8"), std::string::npos) << e->message;
  EXPECT_NE(e->message.find("1.5 diameters"), std::string::npos) << e->message;

  CaseParams fine = p;
  fine.gas.cells_x = 50;  // 1.2 mm across
  EXPECT_TRUE(find(validate(fine).errors, "gas.cells_x")) << dump(validate(fine));
  CaseParams flat_fine = paper();
  flat_fine.gas.cells_x = 50;
  EXPECT_FALSE(find(validate(flat_fine).errors, "gas.cells_x"));
  EXPECT_TRUE(find(validate(flat_fine).warnings, "gas.cells_x"));
}

TEST(ParamsValidate, TheMonolayerVoidageNeedsOneCellThrough) {
  CaseParams p = paper();
  p.gas.voidage_model = VoidageModel::kMonolayer3D;
  EXPECT_FALSE(find(validate(p).errors, "gas.voidage_model"));
  p.geometry.thickness = 0.01;
  p.gas.cells_y = 3;
  const FieldError* e = find(validate(p).errors, "gas.voidage_model");
  ASSERT_NE(e, nullptr) << dump(validate(p));
  EXPECT_NE(e->message.find("gas.cells_y = 3"), std::string::npos) << e->message;

  CaseParams plates = paper();
  plates.gas.front_back_walls = SideWallCondition::kFreeSlip;
  EXPECT_TRUE(find(validate(plates).warnings, "gas.front_back_walls")) << dump(validate(plates));
}

}  // namespace
}  // namespace hotbed::params
