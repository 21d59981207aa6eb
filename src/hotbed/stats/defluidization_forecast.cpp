#include "hotbed/stats/defluidization_forecast.h"

#include <algorithm>
#include <cmath>

#include "hotbed/stats/defluidization.h"

namespace hotbed::stats {

std::array<double, ForecastFit::kStateSize> ForecastFit::to_array() const {
  return {sums[0], sums[1], sums[2], sums[3], sums[4], first, last};
}

ForecastFit ForecastFit::from_array(const std::array<double, kStateSize>& a) {
  ForecastFit fit;
  std::copy_n(a.begin(), fit.sums.size(), fit.sums.begin());
  fit.first = a[5];
  fit.last = a[6];
  return fit;
}

void add_frame(ForecastFit& fit, double since_gas_on, double index) {
  if (since_gas_on < kForecastStart || !std::isfinite(index)) return;
  if (fit.first >= 0.0) {
    const double decay = std::exp(-(since_gas_on - fit.last) / kForecastMemory);
    for (double& s : fit.sums) s *= decay;
  } else {
    fit.first = since_gas_on;
  }
  fit.last = since_gas_on;
  const double x = since_gas_on - kForecastStart;
  fit.sums[0] += 1.0;
  fit.sums[1] += x;
  fit.sums[2] += index;
  fit.sums[3] += x * x;
  fit.sums[4] += x * index;
}

std::optional<double> raw_time_to_alarm(const ForecastFit& fit) {
  if (fit.first < 0.0 || fit.last - fit.first < kForecastEvidence) return std::nullopt;
  const auto& [n, sx, sy, sxx, sxy] = fit.sums;
  const double det = n * sxx - sx * sx;
  if (det <= 0.0) return std::nullopt;
  const double slope = (n * sxy - sx * sy) / det;
  if (!(slope > 0.0)) return std::nullopt;
  const double level = (sy - slope * sx) / n + slope * (fit.last - kForecastStart);
  return std::max(0.0, (kAlarmThreshold - level) / slope);
}

std::optional<Forecast> forecast(const ForecastFit& fit) {
  const auto raw = raw_time_to_alarm(fit);
  if (!raw) return std::nullopt;
  const Forecast f{kForecastMedian * *raw, kForecastLow * *raw, kForecastHigh * *raw};
  if (f.expected > kForecastHorizon) return std::nullopt;
  return f;
}

}  // namespace hotbed::stats
