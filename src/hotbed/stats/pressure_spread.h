#pragma once
// The spread of the pressure drop over the last half second (docs/model.md §21): rising and
// bursting bubbles make ΔP fluctuate, a locked bed does not, even around a void that no longer
// moves (which the bubble fraction still counts as a bubble, docs/paper.md §5).
//
//   spread = standard deviation of ΔP/(W/A) over the stats frames of the last kSpreadWindow
//            [-], once frames have been gathered for that long (none before)
//   still  = clamp(1 − spread/kBubblingSpread, 0, 1): 0 while the bed bubbles, 1 when its
//            pressure is still
//
// A bubbling bed of the paper's size spreads 0.04–0.15; beds defluidized through, below 0.005.

#include <optional>
#include <vector>

namespace hotbed::stats {

inline constexpr double kSpreadWindow = 0.5;     ///< [s]
inline constexpr double kBubblingSpread = 0.01;  ///< spread below which bubbling fades [-]

/// The ΔP/(W/A) of the recent frames, oldest first (part of the run state: checkpointed).
struct PressureWindow {
  std::vector<double> time;   ///< [s]
  std::vector<double> ratio;  ///< ΔP/(W/A) [-]
  double since = 0.0;         ///< time of the first frame gathered [s]
};

/// Adds the frame at `time` [s] and drops those older than kSpreadWindow before it.
void add_frame(PressureWindow& w, double time, double ratio);

/// The spread of the window, or nullopt until it spans kSpreadWindow.
std::optional<double> pressure_spread(const PressureWindow& w);

/// clamp(1 − spread/kBubblingSpread, 0, 1).
double still_pressure(double spread);

}  // namespace hotbed::stats
