// PHYSICS.md §9 item 12: two hot spheres pressed gently together sinter into one body, which
// then falls, bounces on the distributor plate and spins as one.
//
// Two 1 mm PE spheres at 130 °C (μ_p ≈ 1.0e5 Pa s) just touching, 5 mm above the plate, their
// line of centres tilted by 30°, are pressed together by equal and opposite forces of 2e-5 N
// (about four times a sphere's weight) for 20 ms, under gravity (both fall freely meanwhile).
// The neck grows as f_coh = 971.9 t/μ N (PHYSICS.md §5), passing the largest repulsive load of
// the contact, ≈ 2e-5 N, after ≈ 2 ms; with `judge: continuous` the pair then sinters during
// the contact (the default judgement at separation needs something that pulls the pair apart,
// which two spheres alone do not have). The body falls, its lower member hits the plate first,
// off the centre of mass, so it bounces and turns.
//
// Checked: exactly one sintering, within the expected time; both spheres in one body from then
// on; their distance stays what it was at the merge (a rigid body, not two spheres held by a
// spring); after the impact the body rises and rotates; the members' velocities are the
// rigid-body ones, V + ω × (x_k − x_c), to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "two_body_setup.h"

using namespace hotbed;

namespace {

// Equal and opposite forces along the line of centres while `on`.
class Press : public sim::ParticleForcing {
 public:
  explicit Press(double force) : force_(force) {}
  void add_forces(particles::ParticleStore& p) override {
    if (!on) return;
    const Vec3 n = (p.position[1] - p.position[0]).normalized();
    p.force[p.id[0] == 0 ? 0 : 1] += force_ * n;
    p.force[p.id[0] == 0 ? 1 : 0] -= force_ * n;
  }
  bool on = true;

 private:
  double force_;
};

}  // namespace

TEST(Sintering, TwoHotSpheresBecomeOneBodyThatFallsBouncesAndSpins) {
  params::CaseParams p = test_support::dem_only_case();
  p.bridges.enabled = true;
  p.bridges.judgement = params::BridgeJudgement::kContinuous;
  p.geometry.width = 0.01;
  p.geometry.height = 0.02;
  p.numerics.dem_time_step = 5e-7;
  sim::SimulationState s = test_support::make_state(p);
  const double hot = 403.15;  // 130 °C
  const double r = 0.5e-3, tilt = std::numbers::pi / 6;
  const Vec3 axis(std::cos(tilt), 0.0, std::sin(tilt));
  const Vec3 centre(0.005, 0.5e-3, 0.005);
  s.particles.add(centre - r * axis, Vec3::Zero(), Vec3::Zero(), r, 920.0, hot, 0);
  s.particles.add(centre + r * axis, Vec3::Zero(), Vec3::Zero(), r, 920.0, hot, 0);
  sim::DemStepper stepper(p, 1);
  stepper.prepare(s);
  Press press(2e-5);

  int steps = 0;
  double sinter_time = -1.0;
  for (; steps < 40000; ++steps) {  // 20 ms pressed
    ASSERT_TRUE(stepper.step(s, &press).ok());
    if (s.sintered_pairs > 0 && sinter_time < 0.0) sinter_time = s.time;
  }
  press.on = false;
  ASSERT_EQ(s.sintered_pairs, 1);
  // f_coh reaches the ≈ 2e-5 N the press puts on the contact after 2e-5 · μ/971.9 ≈ 2 ms.
  EXPECT_GT(sinter_time, 1e-3);
  EXPECT_LT(sinter_time, 6e-3);
  ASSERT_EQ(s.bodies.size(), 1u);
  ASSERT_EQ(s.particles.body[0], 0);
  ASSERT_EQ(s.particles.body[1], 0);
  const double distance = (s.particles.position[1] - s.particles.position[0]).norm();
  EXPECT_LT(distance, 2 * r) << "merged while in contact";
  EXPECT_GT(distance, 2 * r - 1e-6);

  // The fall (≈ 0.03 s from 5 mm) and the bounce.
  double max_spin = 0.0, max_rise = -1.0, max_distance_error = 0.0, max_rigid_error = 0.0;
  bool bounced = false;
  for (int k = 0; k < 100000; ++k) {  // 0.05 s
    ASSERT_TRUE(stepper.step(s).ok());
    const auto& x = s.particles.position;
    max_distance_error = std::max(max_distance_error, std::abs((x[1] - x[0]).norm() - distance));
    const Vec3 v_body = s.bodies.velocity[0];
    const Vec3 w_body = s.bodies.angular_velocity[0];
    for (int m = 0; m < 2; ++m) {
      const Vec3 rigid = v_body + w_body.cross(x[m] - s.bodies.position[0]);
      max_rigid_error = std::max(max_rigid_error, (s.particles.velocity[m] - rigid).norm());
    }
    ASSERT_EQ(s.particles.body[0], s.particles.body[1]) << "the body came apart";
    bounced = bounced || v_body.z() > 0.0;
    if (bounced) {
      max_rise = std::max(max_rise, v_body.z());
      max_spin = std::max(max_spin, w_body.norm());
    }
  }
  EXPECT_EQ(s.sintered_pairs, 1);
  EXPECT_LT(max_distance_error, 1e-12) << "members keep their distance";
  EXPECT_LT(max_rigid_error, 1e-12) << "members move with the body";
  EXPECT_TRUE(bounced) << "the body never rose off the plate";
  EXPECT_GT(max_rise, 0.05) << "a bounce (it hits the plate at about 0.3 m/s)";
  EXPECT_GT(max_spin, 10.0) << "an off-centre impact makes the body turn [rad/s]";
  std::printf("sintered at t = %.4g s; distance %.9e m; bounce v_z %.3f m/s; spin %.1f rad/s\n",
              sinter_time, distance, max_rise, max_spin);
}
