#pragma once
// The gas inlet as a blower starts it: the superficial velocity at the distributor rises
// linearly from 0 to its value U over t_ramp after the gas is switched on (the end of settling),
//
//   U_in(t) = U · min(1, t / t_ramp)      t ≥ 0 the time since gas-on [s], U [m/s],
//
// and is U from the start when t_ramp = 0 (gas.inlet_velocity_ramp_s; the default, so every
// older case keeps its meaning). A bed given its full flow at once is blown apart by the
// first bubble; a ramp lets it expand and bubble as a real start-up does.

#include <algorithm>

namespace hotbed::gas {

/// U_in(t) [m/s] for the full velocity `full` [m/s], ramp time `ramp_s` [s] and time since
/// gas-on `since_gas_on` [s].
inline double ramped_inlet_velocity(double full, double ramp_s, double since_gas_on) {
  if (ramp_s <= 0.0) return full;
  return full * std::clamp(since_gas_on / ramp_s, 0.0, 1.0);
}

}  // namespace hotbed::gas
