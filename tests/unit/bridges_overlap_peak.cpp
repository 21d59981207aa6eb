// The peak of the overlap between the steps (bridges/overlap_peak.h): exact for a parabola,
// far closer than the largest sample for a collision's sine, and only where the middle sample
// is the largest.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hotbed/bridges/overlap_peak.h"

using hotbed::bridges::interpolated_peak;

TEST(OverlapPeak, ExactForAParabola) {
  // δ(t) = 3 − (t − 0.3)², sampled at t = −1, 0, 1: the vertex is 3.
  const auto d = [](double t) { return 3.0 - (t - 0.3) * (t - 0.3); };
  EXPECT_NEAR(interpolated_peak(d(-1), d(0), d(1)), 3.0, 1e-12);
}

TEST(OverlapPeak, CloseToTheSinePeakOfACollision) {
  // ω Δt = 0.32: two 0.8 mm spheres at Δt = 4e-6 s; the peak half a step from the samples
  // is the worst case for the largest sample (1 − cos(0.16) = 1.3 % low).
  const double w_dt = 0.32, offset = 0.5 * w_dt;
  const double a = std::sin(std::numbers::pi / 2 - w_dt + offset);
  const double b = std::sin(std::numbers::pi / 2 + offset);
  const double c = std::sin(std::numbers::pi / 2 + w_dt + offset);
  EXPECT_GT(1.0 - std::max({a, b, c}), 0.012);
  EXPECT_NEAR(interpolated_peak(a, b, c), 1.0, 5e-4) << "fifty times closer";
}

TEST(OverlapPeak, OnlyWhenTheMiddleSampleIsTheLargest) {
  EXPECT_EQ(interpolated_peak(1.0, 2.0, 3.0), 2.0) << "still rising";
  EXPECT_EQ(interpolated_peak(3.0, 2.0, 1.0), 2.0) << "falling since before";
  EXPECT_EQ(interpolated_peak(0.0, 0.0, 0.0), 0.0) << "a fresh contact";
  EXPECT_GE(interpolated_peak(1.0, 2.0, 1.5), 2.0);
  EXPECT_LE(interpolated_peak(1.0, 2.0, 1.5), 2.0 + (2.0 - 1.0) / 8 + 1e-12)
      << "within half a step";
}
