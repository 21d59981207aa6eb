// The translation-only agglomerate model (agglomerates.frozen_rotation, BodyRotation::kFrozen):
// a body keeps its orientation under any torque while its centre still moves, and freezing
// removes exactly its rotational energy ½ L·ω.
#include <gtest/gtest.h>

#include "bodies_support.h"

using namespace bodies_support;
namespace bodies = hotbed::bodies;

TEST(FrozenRotation, BodiesTranslateButNeverTurn) {
  ParticleStore p;
  BodyStore b;
  const std::vector<Vec3> x = {Vec3(0, 0, 0), Vec3(1e-3, 0, 0)};
  const int body = make_body(b, p, x, {5e-4, 5e-4}, Vec3::Zero(), Vec3(0, 0, 50.0));
  ASSERT_EQ(body, 0);
  const double expected = hotbed::bodies::kinetic_energy(b, 0);  // all rotational: V = 0
  const double spin = bodies::freeze_rotation(b, p, 0);
  EXPECT_NEAR(spin, expected, 1e-12 * expected);
  EXPECT_GT(spin, 0.0);
  EXPECT_EQ(b.angular_momentum[0], Vec3::Zero());
  for (const std::int32_t k : b.members(0)) EXPECT_EQ(p.velocity[k], Vec3::Zero());
  const auto orientation = b.orientation[0];
  // A force and a torque: the body moves, its orientation stays.
  for (int step = 0; step < 100; ++step) {
    b.force[0] = Vec3(1e-6, 0, 0);
    b.torque[0] = Vec3(0, 0, 1e-9);
    bodies::initial_integrate(b, p, 1e-5, bodies::BodyRotation::kFrozen);
    bodies::final_integrate(b, p, 1e-5, bodies::BodyRotation::kFrozen);
  }
  EXPECT_EQ(b.orientation[0], orientation);
  EXPECT_EQ(b.angular_velocity[0], Vec3::Zero());
  EXPECT_GT(b.velocity[0].x(), 0.0);
  for (const std::int32_t k : b.members(0)) EXPECT_EQ(p.angular_velocity[k], Vec3::Zero());
  EXPECT_NEAR((p.position[1] - p.position[0]).x(), 1e-3, 1e-15);  // still along x
  // The same torque turns a free body.
  b.torque[0] = Vec3(0, 0, 1e-9);
  bodies::initial_integrate(b, p, 1e-5, bodies::BodyRotation::kFree);
  EXPECT_NE(b.orientation[0], orientation);
}
