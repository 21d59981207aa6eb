// PHYSICS.md §9.6 at the paper's settings: the reference bed inserted over the whole 0.24 m
// and settled for the paper's 1 s at dt = 5e-7 s packs to 0.06 m within 10 % (bed height as
// twice the mean centre height, see tests/physics/settling_bed_height.cpp).
#include <gtest/gtest.h>

#include <cstdio>

#include "reference_bed.h"

TEST(SettlingSlow, PaperSettlingGivesSixCentimetres) {
  const auto bed = hotbed::test_support::settle_reference_bed(5e-7, 1.0, 0.24);
  std::printf("bed height %.4f m, top sphere %.4f m, KE %.3e J, contacts/sphere %.2f\n", bed.height,
              bed.top, bed.kinetic_energy, bed.contacts_per_sphere);
  EXPECT_NEAR(bed.height, 0.06, 0.006);
  EXPECT_LT(bed.top, 0.08);
  EXPECT_TRUE(bed.inside);
}
