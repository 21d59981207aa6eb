// checkpoint.h5 round trip: every field written comes back identical, and a missing or
// damaged checkpoint is an error that names the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hotbed/bodies/multisphere_merge.h"
#include "hotbed/sim/checkpoint.h"
#include "hotbed/sim/dem_stepper.h"
#include "two_body_setup.h"

using namespace hotbed;
namespace fs = std::filesystem;

namespace {

sim::SimulationState stepped_state(const params::CaseParams& p) {
  auto s = test_support::make_state(p);
  // A row resting on the plate (kn δ = m g), sliding and spinning: lasting wall contacts with
  // tangential history; a second row above it falls onto the first.
  const double r = 0.5e-3, rest = r - 920.0 * 4.0 / 3.0 * 3.14159265 * r * r * r * 9.81 / 800.0;
  for (int i = 0; i < 12; ++i)
    s.particles.add(Vec3(0.001 + 0.0011 * (i % 6), 0.0005, i < 6 ? rest : 0.0017),
                    Vec3(0.01 * (i % 6), 0, 0), Vec3(0, 5.0 * i, 0), r, 920, 368.15 + i, 0);
  EXPECT_TRUE(bodies::glue(s.bodies, s.particles, {0, 1}).ok());
  sim::DemStepper stepper(p, 1);
  stepper.prepare(s);
  for (int k = 0; k < 20000; ++k) stepper.step(s);
  s.frames_written = 7;
  s.snapshots_written = 2;
  for (int k = 0; k < 60; ++k) stats::add_frame(s.pressure_window, 0.2 + 0.01 * k, 1.0 + 0.001 * k);
  for (int k = 0; k < 300; ++k) stats::add_frame(s.forecast_fit, 1.0 + 0.01 * k, 0.1 + 0.002 * k);
  return s;
}

fs::path temp_file(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "hotbed_checkpoint_test";
  fs::create_directories(dir);
  return dir / name;
}

}  // namespace

TEST(Checkpoint, RoundTripRestoresEveryField) {
  const params::CaseParams p = test_support::dem_only_case();
  auto s = stepped_state(p);
  const fs::path file = temp_file("round_trip.h5");
  ASSERT_TRUE(sim::write_checkpoint(file, s, {"{\"name\":\"x\"}", 3}).ok());
  EXPECT_FALSE(fs::exists(file.string() + ".partial"));

  auto back = test_support::make_state(p);
  auto info = sim::read_checkpoint(file, back);
  ASSERT_TRUE(info.ok()) << info.error().to_string();
  EXPECT_EQ(info->case_json, "{\"name\":\"x\"}");
  EXPECT_EQ(info->threads, 3);
  EXPECT_EQ(back.step, 20000);
  EXPECT_EQ(back.time, s.time);
  EXPECT_EQ(back.frames_written, 7);
  EXPECT_EQ(back.snapshots_written, 2);
  EXPECT_EQ(back.particles.position, s.particles.position);
  EXPECT_EQ(back.particles.velocity, s.particles.velocity);
  EXPECT_EQ(back.particles.angular_velocity, s.particles.angular_velocity);
  EXPECT_EQ(back.particles.force, s.particles.force);
  EXPECT_EQ(back.particles.torque, s.particles.torque);
  EXPECT_EQ(back.particles.temperature, s.particles.temperature);
  EXPECT_EQ(back.particles.body, s.particles.body);
  EXPECT_EQ(back.particles.id, s.particles.id);
  EXPECT_EQ(back.bodies.orientation, s.bodies.orientation);
  EXPECT_EQ(back.bodies.angular_momentum, s.bodies.angular_momentum);
  EXPECT_EQ(back.bodies.member_particle, s.bodies.member_particle);
  EXPECT_EQ(back.neighbors.offsets(), s.neighbors.offsets());
  EXPECT_EQ(back.neighbors.neighbors(), s.neighbors.neighbors());
  EXPECT_EQ(back.pairs.shear, s.pairs.shear);
  EXPECT_EQ(back.pairs.touching, s.pairs.touching);
  EXPECT_EQ(back.walls.shear, s.walls.shear);
  EXPECT_EQ(back.walls.touching, s.walls.touching);
  ASSERT_FALSE(s.pressure_window.time.empty());
  EXPECT_EQ(back.pressure_window.time, s.pressure_window.time);
  EXPECT_EQ(back.pressure_window.ratio, s.pressure_window.ratio);
  EXPECT_EQ(back.pressure_window.since, s.pressure_window.since);
  ASSERT_TRUE(stats::forecast(s.forecast_fit)) << "the stepped state has a forecast to carry";
  EXPECT_EQ(back.forecast_fit.to_array(), s.forecast_fit.to_array());
  // The stepped state really has contact history to carry.
  EXPECT_GE(s.walls.contacts(), 1);
  double shear = 0.0;
  for (const Vec3& d : s.walls.shear_by_sphere()) shear += d.norm();
  EXPECT_GT(shear, 0.0);
}

TEST(Checkpoint, MissingOrDamagedFileIsAnErrorNamingIt) {
  const params::CaseParams p = test_support::dem_only_case();
  auto s = test_support::make_state(p);
  const fs::path missing = temp_file("does_not_exist.h5");
  fs::remove(missing);
  auto r = sim::read_checkpoint(missing, s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().to_string().find("does_not_exist.h5"), std::string::npos);

  const fs::path damaged = temp_file("damaged.h5");
  std::ofstream(damaged) << "not an HDF5 file";
  r = sim::read_checkpoint(damaged, s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().to_string().find("damaged.h5"), std::string::npos);
}
