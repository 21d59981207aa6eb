#pragma once
// The defluidization forecast (docs/model.md §22): how long until the defluidization index
// (stats/defluidization.h) reaches the alarm threshold, from the frames the run has seen.
//
//   fit        least squares of the index y on x = t − kForecastStart (t: time since gas-on
//              [s]) over the frames since kForecastStart, each weighted exp(−age/kForecastMemory),
//              kept as five running sums Σw, Σw x, Σw y, Σw x², Σw x y (decayed at each frame)
//   slope  b = (S0 S4 − S1 S2) / (S0 S3 − S1²),  level now  y(x) = (S2 − b S1)/S0 + b x
//   raw    r = max(0, (kAlarmThreshold − y(x)) / b)   [s], only for b > 0 and once the fit holds
//              kForecastEvidence of frames
//   forecast = kForecastMedian · r,  interval [kForecastLow · r, kForecastHigh · r]   [s]
//
// The three factors are the median and the 10 % and 90 % quantiles of (true time to the alarm)/r
// over the frames of the study's defluidizing runs (cases/study/forecast_calibration.py,
// docs/paper.md §7), so the interval is meant to hold the alarm in about 80 % of frames. The
// index rises faster near the alarm than its trend so far, hence a median below 1. No forecast
// is made beyond kForecastHorizon: a bed whose index rises slowly is not being warned about, nor
// (sim/run.cpp) once the alarm has fired, until it is re-armed: the alarm is no longer ahead.
//
// Judged on those runs (docs/paper.md §7), the forecast misses the target of 25 % at half-way
// in four of six runs and warns in the 100 °C bed, which never defluidized in its 20 s: the
// index's trend alone does not separate a bed that will lock from one that will not.

#include <array>
#include <cstddef>
#include <optional>
#include <tuple>

namespace hotbed::stats {

inline constexpr double kForecastStart = 1.0;      ///< gas flow before frames are fitted [s]
inline constexpr double kForecastMemory = 15.0;    ///< the fit's forgetting time [s]
inline constexpr double kForecastEvidence = 2.0;   ///< fitted frames before a forecast [s]
inline constexpr double kForecastHorizon = 12.0;   ///< no forecast beyond [s]
inline constexpr double kForecastMedian = 0.4643;  ///< forecast = this × r [-]
inline constexpr double kForecastLow = 0.1245;     ///< the interval's low end = this × r [-]
inline constexpr double kForecastHigh = 1.1346;    ///< and its high end [-]

/// The fit's running state (part of the run state: checkpointed).
struct ForecastFit {
  std::array<double, 5> sums{};  ///< Σw, Σw x, Σw y, Σw x², Σw x y
  double first = -1.0;           ///< time of the first fitted frame [s]; < 0: none yet
  double last = -1.0;            ///< time of the latest [s]

  static constexpr std::size_t kStateSize = 7;  ///< the sums, first and last
  std::array<double, kStateSize> to_array() const;
  static ForecastFit from_array(const std::array<double, kStateSize>& a);
};

static_assert(ForecastFit::kStateSize == std::tuple_size_v<decltype(ForecastFit::sums)> + 2);

/// Time from the frame to the expected alarm [s], and its interval.
struct Forecast {
  double expected = 0.0;
  double low = 0.0;
  double high = 0.0;
};

/// Adds the frame at `since_gas_on` [s] with defluidization index `index` (frames before
/// kForecastStart are not fitted).
void add_frame(ForecastFit& fit, double since_gas_on, double index);

/// The raw extrapolation r [s] of the fit, or nullopt (too little evidence, index not rising).
std::optional<double> raw_time_to_alarm(const ForecastFit& fit);

/// The calibrated forecast, or nullopt when none is made or it lies beyond kForecastHorizon.
std::optional<Forecast> forecast(const ForecastFit& fit);

}  // namespace hotbed::stats
