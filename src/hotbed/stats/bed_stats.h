#pragma once
// Fluidization statistics of a stats frame (DESIGN.md §4 /timeseries, PHYSICS.md §7), from the
// particles and the gas field:
//
//   bed_weight_per_area  W/A = Σ m_i |g| / (width · thickness)                      [Pa]
//   pressure_drop_ratio  ΔP / (W/A); ≈ 1 while the bed is fluidized, < 1 when gas bypasses a
//                        defluidized (channelled or agglomerated) bed                 [-]
//   bed_height           2 · Σ V_i z_i / Σ V_i: twice the volume-weighted mean height of the
//                        sphere centres (the surface of a uniform bed of height H has z̄ = H/2,
//                        so a few splashed spheres move it little)                   [m]
//   bubble_fraction      share of the cells with centre below bed_height whose ε > 0.8  [-]
//   voidage_profile      mean ε of each cell layer (over x–y), bottom to top [-]
//
// ΔP itself (inlet minus outlet, net of the gas head) comes from the gas module.

#include <vector>

#include "hotbed/gas/gas_field.h"
#include "hotbed/particles/particle_store.h"

namespace hotbed::stats {

/// Voidage above which a bed cell counts as part of a bubble.
inline constexpr double kBubbleVoidage = 0.8;

struct BedStats {
  double pressure_drop = 0.0;        ///< [Pa]
  double pressure_drop_ratio = 0.0;  ///< [-]
  double bed_height = 0.0;           ///< [m]
  double bubble_fraction = 0.0;      ///< [-]
  std::vector<double> voidage_profile;
};

/// Σ m |g| / (width · thickness) [Pa].
double bed_weight_per_area(const particles::ParticleStore& p, double gravity_magnitude,
                           double width, double thickness);

/// Twice the volume-weighted mean height of the sphere centres [m]; 0 without spheres.
double bed_height(const particles::ParticleStore& p);

/// Share of the cells below `height` [m] with ε > kBubbleVoidage; 0 when no cell is below.
double bubble_fraction(const gas::GasField& gas, double height);

/// The mean of a cell field over each cell layer (its nx ny cells), k = 0 (bottom) … nz − 1.
std::vector<double> layer_means(const gas::GasGrid& grid, const std::vector<double>& cell_values);

/// Mean ε of each cell layer, k = 0 (bottom) … nz − 1.
std::vector<double> voidage_profile(const gas::GasField& gas);

/// All of the above for one frame; `pressure_drop` [Pa] from the gas module.
BedStats compute_bed_stats(const particles::ParticleStore& p, const gas::GasField& gas,
                           double pressure_drop, double gravity_magnitude);

}  // namespace hotbed::stats
