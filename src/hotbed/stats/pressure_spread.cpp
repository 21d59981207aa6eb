#include "hotbed/stats/pressure_spread.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace hotbed::stats {
namespace {
constexpr double kTimeTolerance = 1e-6;  // s: frame times are sums of steps
}  // namespace

void add_frame(PressureWindow& w, double time, double ratio) {
  if (w.time.empty()) w.since = time;
  w.time.push_back(time);
  w.ratio.push_back(ratio);
  std::size_t old = 0;
  while (old < w.time.size() && w.time[old] <= time - kSpreadWindow + kTimeTolerance) ++old;
  w.time.erase(w.time.begin(), w.time.begin() + static_cast<std::ptrdiff_t>(old));
  w.ratio.erase(w.ratio.begin(), w.ratio.begin() + static_cast<std::ptrdiff_t>(old));
}

std::optional<double> pressure_spread(const PressureWindow& w) {
  if (w.time.empty() || w.time.back() - w.since < kSpreadWindow - kTimeTolerance)
    return std::nullopt;
  double mean = 0.0;
  for (double r : w.ratio) mean += r;
  mean /= static_cast<double>(w.ratio.size());
  double square = 0.0;
  for (double r : w.ratio) square += (r - mean) * (r - mean);
  return std::sqrt(square / static_cast<double>(w.ratio.size()));
}

double still_pressure(double spread) {
  return std::clamp(1.0 - spread / kBubblingSpread, 0.0, 1.0);
}

}  // namespace hotbed::stats
