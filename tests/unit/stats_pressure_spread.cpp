// The spread of ΔP/(W/A) over the last half second, and its part in the defluidization index:
// a still pressure counts as no bubbles even where a void still counts as one, a fluctuating
// one changes nothing, and nothing is said before the window has filled.
#include <gtest/gtest.h>

#include <cmath>

#include "hotbed/stats/defluidization.h"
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

stats::BedStats bed_stats(double ratio, double bubbles) {
  stats::BedStats b;
  b.pressure_drop_ratio = ratio;
  b.bubble_fraction = bubbles;
  return b;
}

particles::ParticleStore moving_bottom() {
  particles::ParticleStore p;
  for (int i = 0; i < 4; ++i)
    p.add(Vec3(0.003 * i + 0.001, 5e-4, 0.002), Vec3(0, 0, 0.2), Vec3::Zero(), 5e-4, 920, 368, 0);
  return p;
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

TEST(PressureSpread, AStillPressureCountsAsNoBubblesWhereAVoidRemains) {
  // A locked bed around a void that no longer moves: 5 % of the cells are void (a bubbling
  // bed's share, so the bubble fraction alone says "bubbling"), but the pressure is still.
  const auto bed = bed_stats(0.9, stats::kBubblingFraction);
  const auto alone = stats::defluidization(moving_bottom(), gas::GasGrid{}, bed);
  EXPECT_DOUBLE_EQ(alone.no_bubbles, 0.0);
  const auto still = stats::defluidization(moving_bottom(), gas::GasGrid{}, bed, 0.0);
  EXPECT_DOUBLE_EQ(still.still_pressure, 1.0);
  EXPECT_DOUBLE_EQ(still.no_bubbles, 1.0);
  EXPECT_NEAR(still.index - alone.index, 0.25, 1e-12);
  // A bubbling bed's fluctuating pressure changes nothing.
  const auto bubbling = stats::defluidization(moving_bottom(), gas::GasGrid{}, bed, 0.05);
  EXPECT_DOUBLE_EQ(bubbling.no_bubbles, 0.0);
  EXPECT_DOUBLE_EQ(bubbling.index, alone.index);
  // With fewer bubbles than that, the larger of the two indicators counts.
  const auto few = stats::defluidization(moving_bottom(), gas::GasGrid{},
                                         bed_stats(0.9, 0.25 * stats::kBubblingFraction), 0.008);
  EXPECT_NEAR(few.no_bubbles, 0.75, 1e-12);
}
