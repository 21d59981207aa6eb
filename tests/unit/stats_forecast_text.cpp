// The forecast in words: bed time with its interval, and the wall-clock time it takes at the
// run's present speed (left out while that is unknown).
#include <gtest/gtest.h>

#include "hotbed/stats/forecast_text.h"

using namespace hotbed;

TEST(ForecastText, BedTimeIntervalAndWallClock) {
  const stats::Forecast f{6.0, 1.6, 14.7};
  EXPECT_EQ(stats::forecast_text(f, 120.0),
            "defluidization expected in 6.0 s of bed time (1.6–14.7 s), about 12 min at the "
            "present speed");
  EXPECT_EQ(stats::forecast_text(f, std::nullopt),
            "defluidization expected in 6.0 s of bed time (1.6–14.7 s)");
  EXPECT_EQ(stats::forecast_text(f, 0.0),
            "defluidization expected in 6.0 s of bed time (1.6–14.7 s)");
}

TEST(ForecastText, WallDurations) {
  EXPECT_EQ(stats::wall_duration_text(40.0), "40 s");
  EXPECT_EQ(stats::wall_duration_text(720.0), "12 min");
  EXPECT_EQ(stats::wall_duration_text(9000.0), "2.5 h");
}
