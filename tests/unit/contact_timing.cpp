// Where a contact starts and ends inside the step (contact/contact_timing.h): exact for a pair
// that moves at constant speed, the whole step when the rate says the pair was not closing or
// opening, and the sign of the overlap rate.
#include "hotbed/contact/contact_timing.h"

#include <gtest/gtest.h>

using namespace hotbed;
using namespace hotbed::contact;

TEST(ContactTiming, OverlapGrowsWhenTheSpheresApproach) {
  const Vec3 n(1, 0, 0);  // from i to j
  EXPECT_DOUBLE_EQ(overlap_rate(n, Vec3(0.3, 0, 0), Vec3(-0.2, 0, 0)), 0.5);
  EXPECT_DOUBLE_EQ(overlap_rate(n, Vec3(-0.3, 0, 0), Vec3(0.2, 0, 0)), -0.5);
  EXPECT_DOUBLE_EQ(overlap_rate(n, Vec3(0, 1, 0), Vec3(0, -1, 0)), 0.0) << "sliding only";
}

TEST(ContactTiming, OnsetShareIsExactAtConstantSpeed) {
  const double dt = 4e-6, rate = 0.01;
  for (double share : {0.1, 0.5, 0.9, 1.0}) {
    // The overlap after `share` of the step in contact at the constant rate.
    EXPECT_NEAR(onset_fraction(rate * share * dt, rate, dt), share, 1e-12);
  }
}

TEST(ContactTiming, OnsetCountsTheWholeStepWhenThePairWasNotClosing) {
  const double dt = 4e-6;
  EXPECT_EQ(onset_fraction(1e-8, -0.01, dt), 1.0) << "separating";
  EXPECT_EQ(onset_fraction(1e-8, 0.0, dt), 1.0) << "at rest";
  EXPECT_EQ(onset_fraction(1e-7, 0.01, dt), 1.0) << "more overlap than one step could make";
}

TEST(ContactTiming, EndShareIsExactAtConstantSpeed) {
  const double dt = 4e-6, rate = -0.01;  // opening
  for (double share : {0.0, 0.25, 0.75, 1.0}) {
    // Still in contact for `share` of the step: the overlap now is −(1 − share) |rate| Δt.
    EXPECT_NEAR(end_fraction(rate * (1.0 - share) * dt, rate, dt), share, 1e-12);
  }
  EXPECT_EQ(end_fraction(-1e-9, 0.01, dt), 1.0) << "not opening: the whole step";
  EXPECT_EQ(end_fraction(-1e-6, rate, dt), 0.0) << "opened before the step: none of it";
}
