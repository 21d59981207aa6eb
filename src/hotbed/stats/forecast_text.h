#pragma once
// The defluidization forecast in words, as the CLI's live line and `hotbed status` show it:
//
//   "defluidization expected in 6.0 s of bed time (1.6–14.7 s), about 12 min at the present speed"
//
// The wall-clock part is the bed time times the wall seconds per simulated second the caller
// knows (the live line: this run's so far; `hotbed status` and the dashboard: the server's
// estimate of the rest); it is left out while that speed is not known.

#include <optional>
#include <string>

#include "hotbed/stats/defluidization_forecast.h"

namespace hotbed::stats {

/// `wall_per_bed_second`: wall-clock seconds per simulated second [-]; nullopt or ≤ 0: unknown.
std::string forecast_text(const Forecast& f, std::optional<double> wall_per_bed_second);

/// A wall-clock duration as people say it: "40 s", "12 min", "2.5 h".
std::string wall_duration_text(double seconds);

}  // namespace hotbed::stats
