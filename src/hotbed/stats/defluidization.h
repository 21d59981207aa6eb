#pragma once
// The defluidization index of a stats frame (PHYSICS.md §7; defined in docs/model.md): four
// indicators, each 0 for a freely bubbling bed and 1 for a defluidized one, averaged:
//
//   support_loss         clamp(1 − ΔP/(W/A), 0, 1): the gas no longer carries the bed's
//                        weight (it bypasses channels or a sintered mass); or, above
//                        kOverloadStart, clamp((ΔP/(W/A) − 1.25)/0.75, 0, 1): the gas pushes
//                        through a bed it cannot lift, as through a fixed bed above Umf (a bed
//                        glued by its bridges; a bubbling bed stays within ±25 % of W/A)
//   no_bubbles           clamp(1 − bubble_fraction/kBubblingFraction, 0, 1): bubbles stop;
//                        or, when larger, still_pressure (stats/pressure_spread.h): the
//                        pressure has stopped fluctuating, so what voids remain do not move
//   immobile_bottom      mass share of the spheres in the bottom layer (centres below two cell
//                        layers, 6 mm in the paper's grid) slower than kImmobileSpeed
//   agglomerated_bottom  mass share of the bottom layer's spheres that belong to agglomerates
//   index                the mean of the four, 0 … 1
//   bottom_temperature   mass-weighted mean temperature of the bottom layer's spheres [K], where
//                        the gas gives up its heat and the bridges grow first (docs/paper.md §6);
//                        not an indicator, but what a forecast needs (docs/paper.md §7)
//
// An alarm is raised when the index rises through kAlarmThreshold and re-armed once it has
// fallen below kAlarmRearm (a hysteresis, so a noisy index raises one alarm, not many). None is
// raised in the first kAlarmGrace of gas flow: a packed bed at gas-on reads as a held one
// (ΔP above its weight, no bubbles) until the gas has lifted it, 10–20 ms in the demo bed.

#include <optional>

#include "hotbed/gas/gas_field.h"
#include "hotbed/particles/particle_store.h"
#include "hotbed/stats/bed_stats.h"

namespace hotbed::stats {

inline constexpr double kBubblingFraction = 0.05;  ///< bubble fraction of a bubbling bed [-]
inline constexpr double kImmobileSpeed = 0.01;     ///< [m/s]
inline constexpr double kOverloadStart = 1.25;     ///< ΔP/(W/A) above which the bed is held [-]
inline constexpr double kOverloadFull = 2.0;       ///< and at which it counts fully [-]
inline constexpr double kAlarmThreshold = 0.5;
inline constexpr double kAlarmRearm = 0.4;
inline constexpr double kAlarmGrace = 0.05;  ///< gas flow before the alarm is watched [s]

struct Defluidization {
  double support_loss = 0.0;
  double no_bubbles = 0.0;
  double still_pressure = 0.0;  ///< 0 until the pressure window is full
  double immobile_bottom = 0.0;
  double agglomerated_bottom = 0.0;
  double index = 0.0;
  double bottom_temperature = 0.0;  ///< [K]; 0 with no sphere in the bottom layer
};

/// The indicators and the index from a frame's bed statistics (ΔP must be finite: gas on) and
/// the spread of ΔP/(W/A) over the last kSpreadWindow, when known.
Defluidization defluidization(const particles::ParticleStore& p, const gas::GasGrid& grid,
                              const BedStats& bed,
                              std::optional<double> pressure_spread = std::nullopt);

}  // namespace hotbed::stats
