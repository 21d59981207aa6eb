#pragma once
// The statistics of one stats frame (DESIGN.md §4 /timeseries): what the engine knows so far.
//
//   kinetic_energy = Σ_i ½ m_i |v_i|² + ½ I_i |ω_i|²   [J]  (members of a rigid body carry the
//   body's rigid motion, so the sum equals ½ M V² + ½ ω·L per body)
//   contacts       sphere–sphere pairs that overlap (members of one body excluded)
//   wall_contacts  sphere–wall contacts
//   agglomerates   bodies of two or more spheres: count, spheres in them, the largest
//
// The run adds what it alone knows: the gas and bed statistics, the log-binned distributions of
// PHYSICS.md §7 and the vertical profiles, exactly as it writes them to results.h5, so that the
// stream carries the same frame as the file. frame_columns.h lists the scalar ones once for
// results.h5, the stream and the CLI.

#include <cstdint>
#include <optional>
#include <vector>

#include "hotbed/contact/pair_history.h"
#include "hotbed/contact/wall_history.h"
#include "hotbed/particles/particle_store.h"
#include "hotbed/stats/bed_stats.h"
#include "hotbed/stats/defluidization.h"
#include "hotbed/stats/defluidization_forecast.h"
#include "hotbed/stats/histogram.h"

namespace hotbed::stats {

/// Profiles over the layers of the gas grid, each the mean over x–y (PHYSICS.md §7, the
/// paper's Fig. 2).
struct VerticalProfiles {
  std::vector<double> z;                     ///< cell centres above the distributor [m]
  std::vector<double> voidage;               ///< [-]
  std::vector<double> gas_temperature;       ///< [K]
  std::vector<double> particle_temperature;  ///< [K]; NaN for a layer without spheres
};

struct FrameStats {
  double time = 0.0;  ///< [s]
  std::int64_t step = 0;
  int phase = 0;  ///< 0 settling, 1 main run
  std::int64_t contacts = 0;
  std::int64_t wall_contacts = 0;
  double kinetic_energy = 0.0;  ///< [J]
  std::int64_t agglomerate_count = 0;
  std::int64_t particles_in_agglomerates = 0;
  std::int64_t largest_agglomerate = 0;    ///< spheres in the largest body (1 if none)
  double mean_particle_temperature = 0.0;  ///< [K]
  double max_particle_temperature = 0.0;   ///< [K]
  /// Bodies by spheres per body, edges agglomerate_size_edges(N): bins 1, 2, …, N−1 and ≥ N
  /// spheres; free spheres count in the bin of 1.
  Histogram agglomerate_size;
  /// Fluidization statistics, in a case with gas; pressure_drop and its ratio are NaN while
  /// the gas is still off (settling).
  std::optional<BedStats> bed;
  /// Once the gas flows: the defluidization indicators and index.
  std::optional<Defluidization> defluidization;
  /// Once the gas flows and the index's trend gives one within kForecastHorizon: the time from
  /// this frame to the expected alarm and its interval [s] (defluidization_forecast.h).
  std::optional<Forecast> forecast;
  /// In a case with gas: the mixing-cup gas temperature at the outlet [K].
  std::optional<double> gas_outlet_temperature;
  /// In a case with gas: U [m/s] the distributor gave in the latest gas step (0 while settling;
  /// rising over gas.inlet_velocity_ramp_s after gas-on).
  std::optional<double> inlet_superficial_velocity;
  /// With solid bridges: touching contacts with a bridge, and pairs sintered so far.
  std::optional<std::int64_t> bridges;
  std::int64_t sintered_pairs = 0;
  /// Kinetic energy lost in merges so far [J].
  double merge_energy_loss = 0.0;
  /// Spheres that have left through the open top so far, and their mass [kg].
  std::int64_t elutriated_spheres = 0;
  double elutriated_mass = 0.0;
  /// Agglomerates (bodies of two or more spheres) by mass, log bins [kg].
  Histogram agglomerate_mass;
  /// Durations of the contacts that ended since the previous frame, log bins [s].
  Histogram contact_time;
  /// With solid bridges, log bins [N]: f_coh of the contacts with a bridge now, and f_rep,max of
  /// the contacts judged since the previous frame.
  std::optional<Histogram> cohesion_force;
  std::optional<Histogram> repulsion_force;
  /// In a case with gas.
  std::optional<VerticalProfiles> profiles;
};

/// Bin edges [spheres] of the agglomerate-size histogram with `bins` bins: 1, 2, …, bins, ∞.
std::vector<double> agglomerate_size_edges(int bins);

/// Computes a frame from the current state.
FrameStats compute_frame_stats(const particles::ParticleStore& p, const contact::PairHistory& pairs,
                               const contact::WallHistory& walls, int size_bins);

}  // namespace hotbed::stats
