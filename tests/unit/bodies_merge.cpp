// Perfectly inelastic merging (PHYSICS.md §6, §9 item 5): momentum and angular momentum about
// the origin conserved to round-off, energy loss ≥ 0 and equal to hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "bodies_support.h"
#include "hotbed/bodies/multisphere_merge.h"
#include "hotbed/bodies/rigid_integration.h"

namespace {

using bodies_support::add_spheres;
using bodies_support::angular_momentum_origin;
using bodies_support::clump_positions;
using bodies_support::clump_radii;
using bodies_support::kinetic_energy;
using bodies_support::linear_momentum;
using bodies_support::make_body;
using hotbed::Vec3;
using hotbed::bodies::BodyStore;
using hotbed::bodies::MergeResult;
using hotbed::particles::ParticleStore;
namespace bodies = hotbed::bodies;

// Sums of a few dozen products: round-off of order 1e-16 of the largest term; 1e-12 leaves
// room while a missing spin or orbital term is 1e-3 of the total or more.
constexpr double kRoundOff = 1e-12;

// Particle-level totals, and the scales the round-off is relative to.
struct Totals {
  Vec3 momentum;
  Vec3 angular_momentum;
  double energy;
  double momentum_scale = 0.0;
  double angular_scale = 0.0;
};

Totals totals(const ParticleStore& p) {
  Totals t{linear_momentum(p), angular_momentum_origin(p), kinetic_energy(p)};
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double own = 0.4 * p.mass[k] * p.radius[k] * p.radius[k];
    t.momentum_scale += p.mass[k] * p.velocity[k].norm();
    t.angular_scale += p.mass[k] * p.position[k].norm() * p.velocity[k].norm() +
                       own * p.angular_velocity[k].norm();
  }
  return t;
}

// Merges and checks the conservation laws and the energy balance against particle-level sums.
MergeResult merge_and_check(BodyStore& b, ParticleStore& p, int i, int j) {
  const Totals before = totals(p);
  const auto merged = bodies::merge(b, p, i, j);
  EXPECT_TRUE(merged.ok()) << (merged.ok() ? "" : merged.error().to_string());
  if (!merged.ok()) return {};
  EXPECT_TRUE(b.check(p).ok()) << b.check(p).error().to_string();
  EXPECT_EQ(p.body[i], merged->body);
  EXPECT_EQ(p.body[j], merged->body);
  const Totals after = totals(p);
  EXPECT_LE((after.momentum - before.momentum).norm(), kRoundOff * before.momentum_scale);
  EXPECT_LE((after.angular_momentum - before.angular_momentum).norm(),
            kRoundOff * before.angular_scale);
  EXPECT_GE(merged->energy_lost, 0.0);
  EXPECT_NEAR(before.energy - after.energy, merged->energy_lost, kRoundOff * before.energy);
  const auto relative = [](double error, double scale) {
    return scale > 0 ? error / scale : error;
  };
  std::printf(
      "merge %d+%d: |dP| %.1e, |dL_O| %.1e, |dE - loss| %.1e (relative)\n", i, j,
      relative((after.momentum - before.momentum).norm(), before.momentum_scale),
      relative((after.angular_momentum - before.angular_momentum).norm(), before.angular_scale),
      relative(std::abs(before.energy - after.energy - merged->energy_lost), before.energy));
  return *merged;
}

TEST(Merge, HeadOnFreeSpheresLoseReducedMassEnergy) {
  BodyStore b;
  ParticleStore p;
  const double r1 = 5e-4;
  const double r2 = 4e-4;
  const double v = 0.3;
  const Vec3 c(0.02, 0.0005, 0.01);
  add_spheres(p, {c, c + Vec3(r1 + r2, 0.0, 0.0)}, {r1, r2});
  p.velocity[0] = Vec3(v, 0.0, 0.0);
  p.velocity[1] = Vec3(-v, 0.0, 0.0);
  const double m1 = p.mass[0];
  const double m2 = p.mass[1];
  const MergeResult r = merge_and_check(b, p, 0, 1);
  ASSERT_TRUE(r.merged);
  EXPECT_EQ(r.body, 0);
  const double mu = m1 * m2 / (m1 + m2);
  const double expected = 0.5 * mu * (2.0 * v) * (2.0 * v);  // ½ μ v_rel²
  EXPECT_NEAR(r.energy_lost, expected, kRoundOff * expected);
  EXPECT_NEAR(r.energy_before, expected, kRoundOff * expected);
  EXPECT_LE((b.velocity[0] - Vec3((m1 - m2) * v / (m1 + m2), 0.0, 0.0)).norm(), kRoundOff * v);
  EXPECT_LT(b.angular_velocity[0].norm(), kRoundOff * v / r1);
  EXPECT_NEAR(b.mass[0], m1 + m2, kRoundOff * m1);
}

TEST(Merge, ShearingFreeSpheresStartToRotate) {
  // Equal spheres touching along x with ±v along y: L = −2 m r v ẑ about the centre,
  // I_perp = 2.8 m r², so ω = −v/(1.4 r) ẑ and ΔE = m v² − m v²/1.4 = (2/7) m v².
  BodyStore b;
  ParticleStore p;
  const double r = 5e-4;
  const double v = 0.2;
  const Vec3 c(0.01, 0.0, 0.03);
  add_spheres(p, {c - Vec3(r, 0, 0), c + Vec3(r, 0, 0)}, {r, r});
  p.velocity[0] = Vec3(0.0, v, 0.0);
  p.velocity[1] = Vec3(0.0, -v, 0.0);
  const double m = p.mass[0];
  const MergeResult res = merge_and_check(b, p, 1, 0);
  ASSERT_TRUE(res.merged);
  const double expected = 2.0 / 7.0 * m * v * v;
  EXPECT_NEAR(res.energy_lost, expected, kRoundOff * expected);
  const Vec3 w(0.0, 0.0, -v / (1.4 * r));
  EXPECT_LE((b.angular_velocity[0] - w).norm(), kRoundOff * w.norm());
  EXPECT_LE(b.velocity[0].norm(), kRoundOff * v);
  // Members move rigidly: ±x sphere at ∓ ω r along y.
  EXPECT_LE((p.velocity[1] - w.cross(Vec3(r, 0, 0))).norm(), kRoundOff * v);
}

TEST(Merge, SpinningFreeSphereSharesItsSpin) {
  // A sphere spinning about the line of centres with ω0 merges with one at rest: the spin
  // momentum I_s ω0 now drives 2 I_s, so ω = ω0/2 and ΔE = ½ I_s ω0² − ¼ I_s ω0² = ¼ I_s ω0².
  BodyStore b;
  ParticleStore p;
  const double r = 4e-4;
  const double w0 = 800.0;
  const Vec3 c(0.0, 0.0, 0.02);
  add_spheres(p, {c - Vec3(r, 0, 0), c + Vec3(r, 0, 0)}, {r, r});
  p.angular_velocity[0] = Vec3(w0, 0.0, 0.0);
  const double i_s = 0.4 * p.mass[0] * r * r;
  const MergeResult res = merge_and_check(b, p, 0, 1);
  ASSERT_TRUE(res.merged);
  const double expected = 0.25 * i_s * w0 * w0;
  EXPECT_NEAR(res.energy_lost, expected, kRoundOff * expected);
  EXPECT_LE((b.angular_velocity[0] - Vec3(0.5 * w0, 0.0, 0.0)).norm(), kRoundOff * w0);
  EXPECT_EQ(p.angular_velocity[0], b.angular_velocity[0]);
  EXPECT_EQ(p.angular_velocity[1], b.angular_velocity[0]);
}

TEST(Merge, BodyWithFreeSphere) {
  BodyStore b;
  ParticleStore p;
  const std::vector<Vec3> x = clump_positions(Vec3(0.015, 0.0, 0.02));
  make_body(b, p, x, clump_radii(), Vec3(0.1, -0.05, 0.2), Vec3(300.0, -700.0, 450.0));
  // A free sphere touching member 3, moving and spinning on its own.
  const double r = 4e-4;
  const Vec3 dir = Vec3(0.2, -1.0, 0.4).normalized();
  const int free = add_spheres(p, {x[3] + (clump_radii()[3] + r) * dir}, {r})[0];
  p.velocity[free] = Vec3(-0.3, 0.1, 0.05);
  p.angular_velocity[free] = Vec3(-200.0, 100.0, 900.0);
  const MergeResult res = merge_and_check(b, p, free, 1);
  ASSERT_TRUE(res.merged);
  EXPECT_EQ(res.body, 0);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b.members(0).size(), 5u);
  EXPECT_GT(res.energy_lost, 0.0);
}

TEST(Merge, BodyWithBody) {
  BodyStore b;
  ParticleStore p;
  const std::vector<Vec3> x = clump_positions(Vec3(0.01, 0.0, 0.02));
  make_body(b, p, x, clump_radii(), Vec3(0.05, 0.0, -0.1), Vec3(-400.0, 200.0, 100.0));
  // A dumbbell touching member 2 of the clump.
  const double r = 3e-4;
  const Vec3 dir = Vec3(-1.0, 0.3, 0.2).normalized();
  const Vec3 y0 = x[2] + (clump_radii()[2] + r) * dir;
  make_body(b, p, {y0, y0 + 2.0 * r * dir}, {r, r}, Vec3(-0.2, 0.15, 0.3),
            Vec3(50.0, 600.0, -300.0));
  const MergeResult res = merge_and_check(b, p, 2, 5);
  ASSERT_TRUE(res.merged);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b.members(0).size(), 6u);
  EXPECT_GT(res.energy_lost, 0.0);
}

TEST(Merge, MergedBodyCarriesThePartsForces) {
  // The step's particle forces are already in place when bridges merge bodies; the merged
  // body's F and T must hold them, about its new centre, for the next half kick.
  BodyStore b;
  ParticleStore p;
  const std::vector<Vec3> x = clump_positions(Vec3(0.01, 0.0, 0.02));
  make_body(b, p, x, clump_radii(), Vec3::Zero(), Vec3::Zero());
  const double r = 4e-4;
  const int free = add_spheres(p, {x[0] - (clump_radii()[0] + r) * Vec3::UnitX()}, {r})[0];
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.force[k] = Vec3(1e-6 * k, -2e-6, 0.5e-6 * std::cos(k + 0.5));
    p.torque[k] = Vec3(0.0, 1e-10 * k, -1e-10);
  }
  bodies::gather_forces(b, p);
  const MergeResult res = merge_and_check(b, p, 0, free);
  ASSERT_TRUE(res.merged);
  Vec3 force = Vec3::Zero();
  Vec3 torque = Vec3::Zero();
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec3 f = p.force[k];
    force += f;
    torque += (p.position[k] - b.position[0]).cross(f) + p.torque[k].value();
  }
  EXPECT_LE((b.force[0] - force).norm(), kRoundOff * force.norm());
  EXPECT_LE((b.torque[0] - torque).norm(), kRoundOff * torque.norm());
}

TEST(Merge, SameBodyIsNoOp) {
  BodyStore b;
  ParticleStore p;
  make_body(b, p, clump_positions(Vec3::Zero()), clump_radii(), Vec3(0.1, 0, 0), Vec3(10, 20, 30));
  const BodyStore copy = b;
  const auto res = bodies::merge(b, p, 0, 3);
  ASSERT_TRUE(res.ok());
  EXPECT_FALSE(res->merged);
  EXPECT_EQ(res->body, 0);
  EXPECT_EQ(res->energy_lost, 0.0);
  EXPECT_EQ(b.angular_momentum, copy.angular_momentum);
  EXPECT_EQ(b.member_particle, copy.member_particle);
  EXPECT_EQ(b.orientation, copy.orientation);
}

TEST(Merge, RemovedBodiesLeaveCompactIndices) {
  BodyStore b;
  ParticleStore p;
  const std::vector<double> r{4e-4, 4e-4};
  for (int i = 0; i < 3; ++i) {
    const Vec3 s(8e-4 * 2 * i, 0.0, 0.0);  // touching chain of dumbbells along x
    make_body(b, p, {s, s + Vec3(8e-4, 0, 0)}, r, Vec3(0.0, 0.1 * i, 0.0), Vec3::Zero());
  }
  // Bodies 0 and 2 do not touch, but merge does not ask; what matters here is the indexing.
  const MergeResult res = merge_and_check(b, p, 1, 4);
  ASSERT_TRUE(res.merged);
  EXPECT_EQ(b.size(), 2u);
  EXPECT_EQ(res.body, 1);
  EXPECT_EQ(p.body, (std::vector<std::int32_t>{1, 1, 0, 0, 1, 1}));
}

TEST(Merge, MergedBodyMovesAsOne) {
  BodyStore b;
  ParticleStore p;
  const double r = 5e-4;
  const Vec3 c(0.01, 0.0, 0.03);
  add_spheres(p, {c - Vec3(r, 0, 0), c + Vec3(r, 0, 0), c + Vec3(r, 2 * r, 0)}, {r, r, r});
  p.velocity[0] = Vec3(0.0, 0.2, 0.1);
  p.velocity[1] = Vec3(0.0, -0.2, 0.0);
  p.velocity[2] = Vec3(0.1, 0.0, 0.0);
  ASSERT_TRUE(merge_and_check(b, p, 0, 1).merged);
  ASSERT_TRUE(merge_and_check(b, p, 2, 0).merged);
  ASSERT_EQ(b.size(), 1u);
  const Vec3 g(0.0, 0.0, -9.81);
  const auto gravity = [&](ParticleStore& q) {
    for (std::size_t k = 0; k < q.size(); ++k) {
      q.force[k] = q.mass[k] * g;
      q.torque[k] = Vec3::Zero();
    }
  };
  gravity(p);
  bodies::gather_forces(b, p);
  const Vec3 x0 = b.position[0];
  const Vec3 v0 = b.velocity[0];
  const Vec3 l0 = b.angular_momentum[0];
  const double d01 = (p.position[0] - p.position[1]).norm();
  const double d02 = (p.position[0] - p.position[2]).norm();
  const double dt = 5e-7;
  const int steps = 20000;
  for (int n = 0; n < steps; ++n) {
    bodies::initial_integrate(b, p, dt);
    gravity(p);
    bodies::gather_forces(b, p);
    bodies::final_integrate(b, p, dt);
  }
  const double t = dt * steps;
  const Vec3 shift = v0 * t + 0.5 * g * t * t;
  EXPECT_LE((b.position[0] - x0 - shift).norm(), 1e-10 * shift.norm());
  // Gravity exerts no torque about the centre of mass: L changes by round-off only.
  EXPECT_LE((b.angular_momentum[0] - l0).norm(), 1e-9 * l0.norm());
  EXPECT_NEAR((p.position[0] - p.position[1]).norm(), d01, 1e-12 * d01);
  EXPECT_NEAR((p.position[0] - p.position[2]).norm(), d02, 1e-12 * d02);
  // The members turned with the body (ω t ≈ 2.5 rad), they did not just translate.
  EXPECT_GT(b.angular_velocity[0].norm() * t, 1.0);
}

TEST(Glue, GroupOfFreeSpheresBecomesOneBody) {
  BodyStore b;
  ParticleStore p;
  const std::vector<Vec3> x = clump_positions(Vec3(0.005, 0.0, 0.01));
  const std::vector<int> ids = add_spheres(p, x, clump_radii());
  add_spheres(p, {Vec3(0.05, 0.0, 0.05)}, {5e-4});  // stays free
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.velocity[k] = Vec3(0.1 * std::sin(k + 1.0), 0.2 * std::cos(k + 2.0), -0.05 * k);
    p.angular_velocity[k] = Vec3(100.0 * k, -50.0, 30.0);
  }
  const Totals before = totals(p);
  const auto res = bodies::glue(b, p, ids);
  ASSERT_TRUE(res.ok()) << res.error().to_string();
  EXPECT_EQ(res->body, 0);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b.members(0).size(), 4u);
  EXPECT_EQ(p.body[4], -1);
  EXPECT_TRUE(b.check(p).ok());
  const Totals after = totals(p);
  EXPECT_LE((after.momentum - before.momentum).norm(), kRoundOff * before.momentum_scale);
  EXPECT_LE((after.angular_momentum - before.angular_momentum).norm(),
            kRoundOff * before.angular_scale);
  EXPECT_NEAR(before.energy - after.energy, res->energy_lost, kRoundOff * before.energy);
  EXPECT_GT(res->energy_lost, 0.0);

  // Gluing a body member with a free sphere pulls in the whole body.
  const auto more = bodies::glue(b, p, {4, 2});
  ASSERT_TRUE(more.ok());
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b.members(0).size(), 5u);
}

TEST(Glue, BadInputIsAnError) {
  BodyStore b;
  ParticleStore p;
  add_spheres(p, {Vec3::Zero(), Vec3(1e-3, 0, 0)}, {5e-4, 5e-4});
  const auto empty = bodies::glue(b, p, {});
  EXPECT_FALSE(empty.ok());
  const auto outside = bodies::merge(b, p, 0, 7);
  ASSERT_FALSE(outside.ok());
  EXPECT_NE(outside.error().message.find("7"), std::string::npos) << outside.error().message;
  EXPECT_EQ(b.size(), 0u);
  EXPECT_EQ(p.body[0], -1);
  // A sphere merged with itself stays a free sphere.
  const auto alone = bodies::merge(b, p, 1, 1);
  ASSERT_TRUE(alone.ok());
  EXPECT_FALSE(alone->merged);
  EXPECT_EQ(alone->body, -1);
}

}  // namespace
