// The spread of ΔP/(W/A) over the last half second: the standard deviation of the frames in
// the window only, nothing before the window has filled, and the still-pressure indicator it
// gives (its part in the index: stats_defluidization.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "hotbed/stats/pressure_spread.h"

using namespace hotbed;

namespace {

// Frames every 0.01 s from t0 for `seconds`, ΔP/(W/A) = 1 + amplitude·(−1)^k.
stats::PressureWindow frames(double t0, double seconds, double amplitude) {
  stats::PressureWindow w;
  const int n = static_cast<int>(std::lround(seconds / 0.01));
  for (int k = 0; k <= n; ++k)
    stats::add_frame(w, t0 + 0.01 * k, 1.0 + amplitude * (k % 2 ? -1 : 1));
  return w;
}

}  // namespace

TEST(PressureSpread, NothingUntilTheWindowSpansHalfASecond) {
  EXPECT_FALSE(stats::pressure_spread(frames(1.0, 0.3, 0.05)));
  EXPECT_FALSE(stats::pressure_spread(frames(1.0, 0.49, 0.05)));
  EXPECT_TRUE(stats::pressure_spread(frames(1.0, 0.5, 0.05)));
}

TEST(PressureSpread, StandardDeviationOfTheLastHalfSecondOnly) {
  // ±0.05 alternating: the population standard deviation is 0.05.
  auto w = frames(1.0, 0.6, 0.05);
  ASSERT_TRUE(stats::pressure_spread(w));
  EXPECT_NEAR(*stats::pressure_spread(w), 0.05, 1e-3);
  EXPECT_EQ(w.time.size(), 50u) << "0.5 s of frames at 0.01 s";
  EXPECT_GT(w.time.front(), w.time.back() - stats::kSpreadWindow);
  // Then half a second of a still pressure: the old fluctuations are gone from the window.
  for (int k = 1; k <= 50; ++k) stats::add_frame(w, 1.6 + 0.01 * k, 0.9);
  EXPECT_NEAR(*stats::pressure_spread(w), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(w.ratio.front(), 0.9);
}

TEST(PressureSpread, StillPressureIsOneWhenStillAndZeroWhileBubbling) {
  EXPECT_DOUBLE_EQ(stats::still_pressure(0.0), 1.0);
  EXPECT_NEAR(stats::still_pressure(0.5 * stats::kBubblingSpread), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(stats::still_pressure(stats::kBubblingSpread), 0.0);
  EXPECT_DOUBLE_EQ(stats::still_pressure(0.1), 0.0);
}
