// PHYSICS.md §9.6: the 5000 spheres of the reference bed, placed at random without overlap
// and settled under gravity, pack to a bed about 0.06 m high (within 10 %).
// The bed height is taken as twice the mean height of the sphere centres — exact for a
// uniformly packed column and insensitive to the few spheres still bouncing on top.
// Time step 2e-6 s (the top of the accurate range of PHYSICS.md §2, 19 steps per 0.8 mm
// collision) keeps this test short; the slow suite settles at the paper's 5e-7 s.
#include <gtest/gtest.h>

#include <cstdio>

#include "hotbed/particles/insertion.h"
#include "hotbed/stats/frame_stats.h"
#include "two_body_setup.h"

using namespace hotbed;

TEST(Settling, ReferenceBedPacksToSixCentimetres) {
  params::CaseParams p = test_support::dem_only_case();
  p.seed = 2024;
  p.insertion.species = {{2500, 1.0e-3, 0, 368.15}, {2500, 0.8e-3, 0, 368.15}};
  p.numerics.dem_time_step = 2e-6;
  // Placed in the lower half of the bed (28 % solids) so the fall and the settling take 0.3 s.
  p.insertion.region_min = Vec3(0.0, 0.0, 0.0);
  p.insertion.region_max = Vec3(0.06, 0.001, 0.12);
  auto s = test_support::make_state(p);
  ASSERT_TRUE(particles::insert_particles(p, s.particles).ok());
  ASSERT_EQ(s.particles.size(), 5000u);
  sim::DemStepper stepper(p, 2);
  stepper.prepare(s);
  const int steps = static_cast<int>(0.3 / p.numerics.dem_time_step);
  for (int k = 0; k < steps; ++k) stepper.step(s);

  double z_sum = 0.0, z_max = 0.0;
  for (const Vec3& x : s.particles.position) {
    z_sum += x.z();
    z_max = std::max(z_max, x.z());
  }
  const double height = 2.0 * z_sum / 5000.0;
  const auto frame = stats::compute_frame_stats(s.particles, s.pairs, s.wall_touching, 2);
  std::printf("bed height %.4f m, top sphere %.4f m, KE %.3e J, contacts/particle %.2f\n",
              height, z_max, frame.kinetic_energy, 2.0 * frame.contacts / 5000.0);
  EXPECT_NEAR(height, 0.06, 0.006);
  EXPECT_LT(z_max, 0.08) << "every sphere has come to the bed";
  EXPECT_GT(frame.contacts, 5000) << "a packed bed has about two contacts per sphere or more";
  for (const Vec3& x : s.particles.position) {
    ASSERT_GE(x.x(), 0.0);
    ASSERT_LE(x.x(), 0.06);
    ASSERT_GE(x.z(), 0.0);
  }
}
