// PHYSICS.md §9.1: head-on sphere–sphere and sphere–wall impacts give the restitution e = 0.9
// within 1 % and last the closed-form collision time tc within 2 %. The tolerances cover the
// discrete contact start and end (one step in ~100) of the velocity Verlet integration.
// Also: a sphere launched sliding on the plate ends rolling at 5/7 of its speed (Coulomb
// friction and the r n × f_t torque), within 1 %.
#include <gtest/gtest.h>

#include <cmath>

#include "hotbed/contact/normal_spring_dashpot.h"
#include "hotbed/core/constants.h"
#include "two_body_setup.h"

using namespace hotbed;

namespace {

struct Impact {
  double restitution;
  double contact_time;
};

Impact collide(double r1, double r2, double speed) {
  params::CaseParams p = test_support::without_walls_or_gravity(test_support::dem_only_case());
  auto s = test_support::make_state(p);
  const double gap = 1e-5;
  s.particles.add(Vec3(0.01, 0.0005, 0.05), Vec3(speed, 0, 0), Vec3::Zero(), r1, 920, 368.15, 0);
  s.particles.add(Vec3(0.01 + r1 + r2 + gap, 0.0005, 0.05), Vec3(-speed, 0, 0), Vec3::Zero(), r2,
                  920, 368.15, 0);
  sim::DemStepper stepper(p, 1);
  stepper.prepare(s);
  const double v_before = 2.0 * speed;
  int in_contact = 0;
  for (int step = 0; step < 4000; ++step) {
    stepper.step(s);
    const auto at = s.particles.index_by_id();  // the engine may reorder spheres in memory
    const double d = (s.particles.position[at[1]] - s.particles.position[at[0]]).norm();
    if (d < r1 + r2) ++in_contact;
  }
  const auto at = s.particles.index_by_id();
  const double v_after = (s.particles.velocity[at[1]] - s.particles.velocity[at[0]]).x();
  return {v_after / v_before, in_contact * stepper.time_step()};
}

double sphere_mass(double r) { return 920.0 * 4.0 / 3.0 * kPi * r * r * r; }

}  // namespace

TEST(Collision, SphereSphereRestitutionAndDuration) {
  for (const auto& [r1, r2] : {std::pair{0.5e-3, 0.5e-3}, {0.5e-3, 0.4e-3}, {0.4e-3, 0.4e-3}}) {
    const Impact impact = collide(r1, r2, 0.05);
    const double tc = contact::collision_time(
        800.0, 0.9, contact::reduced_mass(sphere_mass(r1), sphere_mass(r2)));
    EXPECT_NEAR(impact.restitution, 0.9, 0.009) << r1 << "–" << r2;
    EXPECT_NEAR(impact.contact_time, tc, 0.02 * tc) << r1 << "–" << r2;
  }
}

TEST(Collision, SphereWallRestitutionAndDuration) {
  params::CaseParams p = test_support::dem_only_case();
  p.gravity.enabled = false;
  p.geometry.walls = {false, false, false, false, true};
  auto s = test_support::make_state(p);
  const double r = 0.5e-3;
  s.particles.add(Vec3(0.03, 0.0005, r + 1e-5), Vec3(0, 0, -0.1), Vec3::Zero(), r, 920, 368.15, 0);
  sim::DemStepper stepper(p, 1);
  stepper.prepare(s);
  int in_contact = 0;
  for (int step = 0; step < 2000; ++step) {
    stepper.step(s);
    if (s.particles.position[0].z() < r) ++in_contact;
  }
  const double tc = contact::collision_time(800.0, 0.9, sphere_mass(r));
  EXPECT_NEAR(tc, 7.71e-5, 0.005e-5);
  EXPECT_NEAR(s.particles.velocity[0].z() / 0.1, 0.9, 0.009);
  EXPECT_NEAR(in_contact * stepper.time_step(), tc, 0.02 * tc);
}

TEST(Collision, SlidingSphereEndsRollingAtFiveSevenths) {
  params::CaseParams p = test_support::dem_only_case();
  p.geometry.walls = {false, false, false, false, true};
  auto s = test_support::make_state(p);
  const double r = 0.5e-3, m = sphere_mass(r);
  const double rest = r - m * 9.81 / 800.0;  // resting on the plate: kn δ = m g
  const double v0 = 0.05;
  s.particles.add(Vec3(0.01, 0.0005, rest), Vec3(v0, 0, 0), Vec3::Zero(), r, 920, 368.15, 0);
  sim::DemStepper stepper(p, 1);
  stepper.prepare(s);
  // Sliding lasts 2 v0 / (7 μ g) ≈ 5 ms; run 20 ms.
  for (int step = 0; step < 40000; ++step) stepper.step(s);
  const auto& v = s.particles.velocity[0];
  const auto& w = s.particles.angular_velocity[0];
  EXPECT_NEAR(v.x(), 5.0 / 7.0 * v0, 0.01 * 5.0 / 7.0 * v0);
  EXPECT_NEAR(w.y() * r, v.x(), 0.01 * v.x()) << "rolling without slip: ω r = v";
}
