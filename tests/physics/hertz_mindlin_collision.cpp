// PHYSICS.md §2a: the Hertz–Mindlin law (normal "hertz", damping "tsuji", tangential "mindlin")
// in head-on impacts stepped by the real DemStepper.
// - Undamped (e = 1): the contact lasts t_c = 2.868 (m*²/(R* E*² v))^{1/5} within 1 % at every
//   impact speed (one step is 1/200 of t_c; the closed form's constant is itself rounded to
//   four digits), sphere–sphere of equal and unequal sizes and sphere–wall (R* = r, m* = m),
//   and the spheres leave at their impact speed within 0.1 % (no damping, Verlet is symplectic).
// - Tsuji damping from e = 0.9: the measured restitution is the same at every impact speed
//   (the damping scales with √S_n, so the collision is self-similar in v) to 0.1 %, and lies
//   within 0.5 % of the nominal e (measured: 0.9000–0.9002 over 0.02–0.5 m/s; the β(e) mapping
//   is the linear law's and not exact in general, docs/model.md).
// - Mindlin with friction: a sphere launched sliding on the plate ends rolling at 5/7 of its
//   speed within 1 %, as with the linear tangential law.
#include <gtest/gtest.h>

#include <cmath>

#include "hotbed/contact/normal_hertz.h"
#include "hotbed/core/constants.h"
#include "two_body_setup.h"

using namespace hotbed;

namespace {

constexpr double kDensity = 920.0;

params::CaseParams hertz_case(double restitution) {
  params::CaseParams p = test_support::without_walls_or_gravity(test_support::dem_only_case());
  p.contact.normal_model = "hertz";
  p.contact.damping_model = "tsuji";
  p.contact.tangential_model = "mindlin";
  p.contact.restitution = restitution;
  p.numerics.dem_time_step = 1e-7;
  return p;
}

double sphere_mass(double r) { return kDensity * 4.0 / 3.0 * kPi * r * r * r; }

double e_star(const params::MaterialParams& m) {
  return contact::effective_youngs_modulus(m.youngs_modulus, m.poisson_ratio, m.youngs_modulus,
                                           m.poisson_ratio);
}

struct Impact {
  double restitution;
  double contact_time;
};

Impact collide(const params::CaseParams& p, double r1, double r2, double speed) {
  auto s = test_support::make_state(p);
  const double gap = 1e-6;
  s.particles.add(Vec3(0.01, 0.0005, 0.05), Vec3(speed, 0, 0), Vec3::Zero(), r1, kDensity, 368.15,
                  0);
  s.particles.add(Vec3(0.01 + r1 + r2 + gap, 0.0005, 0.05), Vec3(-speed, 0, 0), Vec3::Zero(), r2,
                  kDensity, 368.15, 0);
  sim::DemStepper stepper(p, 1);
  stepper.prepare(s);
  int in_contact = 0;
  const int steps = static_cast<int>(1e-4 / p.numerics.dem_time_step) + 2000;
  for (int step = 0; step < steps; ++step) {
    stepper.step(s);
    const auto at = s.particles.index_by_id();
    const double d = (s.particles.position[at[1]] - s.particles.position[at[0]]).norm();
    if (d < r1 + r2) ++in_contact;
  }
  const auto at = s.particles.index_by_id();
  const double v_after = (s.particles.velocity[at[1]] - s.particles.velocity[at[0]]).x();
  return {v_after / (2.0 * speed), in_contact * stepper.time_step()};
}

}  // namespace

TEST(HertzMindlin, UndampedContactTimeEqualsTheClosedForm) {
  const params::CaseParams p = hertz_case(1.0);
  for (const auto& [r1, r2] : {std::pair{0.5e-3, 0.5e-3}, {0.5e-3, 0.4e-3}}) {
    for (double speed : {0.05, 0.25, 0.5}) {
      const Impact impact = collide(p, r1, r2, speed);
      const double m_eff = contact::reduced_mass(sphere_mass(r1), sphere_mass(r2));
      const double r_eff = r1 * r2 / (r1 + r2);
      // Each sphere approaches at `speed`: the normal impact speed is twice that.
      const double tc =
          contact::hertz_contact_time(m_eff, r_eff, e_star(p.materials[0]), 2.0 * speed);
      EXPECT_NEAR(impact.contact_time, tc, 0.01 * tc) << r1 << "–" << r2 << " at " << speed;
      EXPECT_NEAR(impact.restitution, 1.0, 1e-3) << r1 << "–" << r2 << " at " << speed;
    }
  }
}

TEST(HertzMindlin, WallContactTimeUsesTheSphereRadiusAndTheWallMaterial) {
  params::CaseParams p = hertz_case(1.0);
  p.geometry.walls = {false, false, false, false, true};
  p.contact.wall_youngs_modulus = 2.0e9;  // a stiffer plate than the spheres
  p.contact.wall_poisson_ratio = 0.3;
  const double r = 0.5e-3, speed = 0.3;
  auto s = test_support::make_state(p);
  s.particles.add(Vec3(0.03, 0.0005, r + 1e-6), Vec3(0, 0, -speed), Vec3::Zero(), r, kDensity,
                  368.15, 0);
  sim::DemStepper stepper(p, 1);
  stepper.prepare(s);
  int in_contact = 0;
  for (int step = 0; step < 3000; ++step) {
    stepper.step(s);
    if (s.particles.position[0].z() < r) ++in_contact;
  }
  const params::MaterialParams& m = p.materials[0];
  const double wall_e_star =
      contact::effective_youngs_modulus(m.youngs_modulus, m.poisson_ratio, 2.0e9, 0.3);
  const double tc = contact::hertz_contact_time(sphere_mass(r), r, wall_e_star, speed);
  EXPECT_NEAR(in_contact * stepper.time_step(), tc, 0.01 * tc);
  // The same sphere against a plate of its own material stays longer: E* is smaller.
  EXPECT_GT(contact::hertz_contact_time(sphere_mass(r), r, e_star(m), speed), 1.2 * tc);
  EXPECT_NEAR(s.particles.velocity[0].z() / speed, 1.0, 1e-3);
}

TEST(HertzMindlin, TsujiRestitutionIsIndependentOfSpeedAndCloseToNominal) {
  const params::CaseParams p = hertz_case(0.9);
  std::vector<double> measured;
  for (double speed : {0.02, 0.1, 0.5}) {
    const Impact impact = collide(p, 0.5e-3, 0.5e-3, speed);
    measured.push_back(impact.restitution);
    EXPECT_NEAR(impact.restitution, 0.9, 0.005 * 0.9) << "at " << speed;
    std::printf("Tsuji e = 0.9: measured %.4f at %.2f m/s\n", impact.restitution, speed);
  }
  for (double e : measured) EXPECT_NEAR(e, measured[0], 0.001 * measured[0]);
  // And damping really acts: the undamped run keeps all its speed.
  EXPECT_LT(measured[0], 0.95);
}

TEST(HertzMindlin, SlidingSphereEndsRollingAtFiveSevenths) {
  params::CaseParams p = hertz_case(0.9);
  p.gravity.enabled = true;
  p.geometry.walls = {false, false, false, false, true};
  p.numerics.dem_time_step = 2e-7;
  auto s = test_support::make_state(p);
  const double r = 0.5e-3, m = sphere_mass(r);
  // Resting on the plate: (4/3) E* √r δ^{3/2} = m g.
  const double e_wall = e_star(p.materials[0]);
  const double rest_overlap = std::pow(3.0 * m * 9.81 / (4.0 * e_wall * std::sqrt(r)), 2.0 / 3.0);
  const double v0 = 0.05;
  s.particles.add(Vec3(0.01, 0.0005, r - rest_overlap), Vec3(v0, 0, 0), Vec3::Zero(), r, kDensity,
                  368.15, 0);
  sim::DemStepper stepper(p, 1);
  stepper.prepare(s);
  // Sliding lasts 2 v0 / (7 μ g) ≈ 5 ms; run 20 ms.
  for (int step = 0; step < 100000; ++step) stepper.step(s);
  const auto& v = s.particles.velocity[0];
  const auto& w = s.particles.angular_velocity[0];
  EXPECT_NEAR(v.x(), 5.0 / 7.0 * v0, 0.01 * 5.0 / 7.0 * v0);
  EXPECT_NEAR(w.y() * r, v.x(), 0.01 * v.x()) << "rolling without slip: ω r = v";
}
