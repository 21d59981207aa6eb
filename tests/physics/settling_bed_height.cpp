// PHYSICS.md §9.6: the 5000 spheres of the reference bed, placed at random without overlap
// and settled under gravity, pack to a bed about 0.06 m high (within 10 %).
// The bed height is taken as twice the mean height of the sphere centres — exact for a
// uniformly packed column and insensitive to the few spheres still bouncing on top.
// Time step 2e-6 s (the top of the accurate range of PHYSICS.md §2, 19 steps per 0.8 mm
// collision) and insertion in the lower half (28 % solids) keep this test short (0.3 s of
// settling); the slow suite settles the whole bed at the paper's 5e-7 s.
#include <gtest/gtest.h>

#include <cstdio>

#include "reference_bed.h"

TEST(Settling, ReferenceBedPacksToSixCentimetres) {
  const auto bed = hotbed::test_support::settle_reference_bed(2e-6, 0.3, 0.12);
  std::printf("bed height %.4f m, top sphere %.4f m, KE %.3e J, contacts/sphere %.2f\n", bed.height,
              bed.top, bed.kinetic_energy, bed.contacts_per_sphere);
  EXPECT_NEAR(bed.height, 0.06, 0.006);
  // LAMMPS settled the same bed with the same contact law to 0.0646 m (tests/data/packed.data,
  // twice its mean centre height); the two codes must agree within 3 %.
  EXPECT_NEAR(bed.height, 0.0646, 0.03 * 0.0646);
  EXPECT_LT(bed.top, 0.08) << "every sphere has come to the bed";
  EXPECT_GT(bed.contacts_per_sphere, 2.0) << "a packed bed has two or more contacts a sphere";
  EXPECT_TRUE(bed.inside);
}
