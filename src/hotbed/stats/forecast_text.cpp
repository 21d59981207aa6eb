#include "hotbed/stats/forecast_text.h"

#include <cmath>
#include <cstdio>

namespace hotbed::stats {

std::string wall_duration_text(double seconds) {
  char text[32];
  if (seconds < 90.0)
    std::snprintf(text, sizeof text, "%.0f s", seconds);
  else if (seconds < 90.0 * 60.0)
    std::snprintf(text, sizeof text, "%.0f min", seconds / 60.0);
  else
    std::snprintf(text, sizeof text, "%.1f h", seconds / 3600.0);
  return text;
}

std::string forecast_text(const Forecast& f, std::optional<double> wall_per_bed_second) {
  char text[160];
  std::snprintf(text, sizeof text, "defluidization expected in %.1f s of bed time (%.1f–%.1f s)",
                f.expected, f.low, f.high);
  std::string out = text;
  if (wall_per_bed_second && *wall_per_bed_second > 0.0 && std::isfinite(*wall_per_bed_second))
    out += ", about " + wall_duration_text(f.expected * *wall_per_bed_second) +
           " at the present speed";
  return out;
}

}  // namespace hotbed::stats
