// The defluidization forecast (stats/defluidization_forecast.h): a series with a known trend
// gives the known time to the alarm, scaled by the calibration; a bubbling or falling series
// gives none; the fit forgets old frames; nothing before the evidence is in; and a fit carried
// across a checkpoint (its state as an array) goes on exactly as the uninterrupted one.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "hotbed/stats/defluidization.h"
#include "hotbed/stats/defluidization_forecast.h"

using namespace hotbed;
using stats::ForecastFit;

namespace {

constexpr double kFrame = 0.01;  // [s], the study's stats interval

// Frames every kFrame from gas-on to `until` [s] with index y(t).
template <typename Index>
ForecastFit frames(double until, Index y) {
  ForecastFit fit;
  for (int k = 0; k * kFrame <= until + 1e-9; ++k) stats::add_frame(fit, k * kFrame, y(k * kFrame));
  return fit;
}

}  // namespace

TEST(DefluidizationForecast, ALinearRiseGivesTheTimeItReachesTheThreshold) {
  // y = 0.1 + 0.02 t reaches 0.5 at t = 20 s; at t = 6 s that is 14 s away.
  const auto fit = frames(6.0, [](double t) { return 0.1 + 0.02 * t; });
  const auto raw = stats::raw_time_to_alarm(fit);
  ASSERT_TRUE(raw);
  EXPECT_NEAR(*raw, 14.0, 1e-6);
  const auto f = stats::forecast(fit);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->expected, stats::kForecastMedian * 14.0, 1e-6);
  EXPECT_NEAR(f->low, stats::kForecastLow * 14.0, 1e-6);
  EXPECT_NEAR(f->high, stats::kForecastHigh * 14.0, 1e-6);
  EXPECT_LT(f->low, f->expected);
  EXPECT_LT(f->expected, f->high);
}

TEST(DefluidizationForecast, NoiseAroundTheTrendAveragesOut) {
  // Bubbles make the index jump from frame to frame: ±0.05 alternating around the same line.
  int k = 0;
  const auto fit =
      frames(8.0, [&k](double t) { return 0.1 + 0.02 * t + (k++ % 2 ? 0.05 : -0.05); });
  const auto raw = stats::raw_time_to_alarm(fit);
  ASSERT_TRUE(raw);
  EXPECT_NEAR(*raw, 12.0, 0.1);
}

TEST(DefluidizationForecast, ABubblingOrRecoveringBedGetsNone) {
  int k = 0;
  const auto flat = frames(15.0, [&k](double) { return 0.12 + (k++ % 2 ? 0.06 : -0.06); });
  // No trend: at most a rounding-level slope, whose extrapolation lies far beyond the horizon.
  const auto raw = stats::raw_time_to_alarm(flat);
  EXPECT_TRUE(!raw || *raw > 1e3) << *raw;
  EXPECT_FALSE(stats::forecast(flat));
  const auto falling = frames(15.0, [](double t) { return 0.4 - 0.01 * t; });
  EXPECT_FALSE(stats::forecast(falling));
}

TEST(DefluidizationForecast, NoneBeyondTheHorizon) {
  // y = 0.1 + 0.002 t: 0.5 at 200 s, far beyond kForecastHorizon even after calibration.
  const auto slow = frames(10.0, [](double t) { return 0.1 + 0.002 * t; });
  ASSERT_TRUE(stats::raw_time_to_alarm(slow));
  EXPECT_GT(stats::kForecastMedian * *stats::raw_time_to_alarm(slow), stats::kForecastHorizon);
  EXPECT_FALSE(stats::forecast(slow));
}

TEST(DefluidizationForecast, NothingBeforeTheEvidenceAndTheStartUpIsNotFitted) {
  // The packed bed at gas-on reads high (up to 0.4); the frames before kForecastStart are not
  // fitted, so a bed that bubbles after its lift has no falling trend to speak of either way.
  const auto early = frames(stats::kForecastStart + stats::kForecastEvidence - 0.05,
                            [](double t) { return 0.1 + 0.05 * t; });
  EXPECT_FALSE(stats::raw_time_to_alarm(early));
  const auto lifted = frames(6.0, [](double t) { return t < 1.0 ? 0.4 : 0.1 + 0.02 * t; });
  ASSERT_TRUE(stats::raw_time_to_alarm(lifted));
  EXPECT_NEAR(*stats::raw_time_to_alarm(lifted), 14.0, 1e-6);
}

TEST(DefluidizationForecast, OldFramesAreForgotten) {
  // Flat at 0.1 for 30 s, then rising 0.04/s for 4 s. Weighting by exp(−age/15 s) gives
  // r = 118.3 s; unweighted least squares over 1–34 s would give 223.9 s (both computed
  // independently with numpy.polyfit).
  const auto y = [](double t) { return t < 30.0 ? 0.1 : 0.1 + 0.04 * (t - 30.0); };
  const auto fit = frames(34.0, y);
  const auto raw = stats::raw_time_to_alarm(fit);
  ASSERT_TRUE(raw);
  EXPECT_NEAR(*raw, 118.28, 0.05);
}

TEST(DefluidizationForecast, AtTheThresholdTheAlarmIsDueNow) {
  const auto fit = frames(25.0, [](double t) { return 0.1 + 0.02 * t; });
  ASSERT_TRUE(stats::forecast(fit));
  EXPECT_EQ(stats::forecast(fit)->expected, 0.0);
}

TEST(DefluidizationForecast, ACarriedFitGoesOnExactlyAsTheUninterruptedOne) {
  const auto y = [](double t) { return 0.1 + 0.015 * t + 0.03 * std::sin(7.0 * t); };
  ForecastFit whole, split;
  for (int k = 0; k <= 800; ++k) {
    stats::add_frame(whole, k * kFrame, y(k * kFrame));
    stats::add_frame(split, k * kFrame, y(k * kFrame));
    if (k == 437) split = ForecastFit::from_array(split.to_array());  // the restart
    if (k > 437) {
      ASSERT_EQ(whole.to_array(), split.to_array()) << k;
      const auto a = stats::forecast(whole), b = stats::forecast(split);
      ASSERT_EQ(a.has_value(), b.has_value());
      if (a) {
        EXPECT_EQ(a->expected, b->expected);
      }
    }
  }
}
