#pragma once
// Everything that evolves during a run (DESIGN.md §3). A checkpoint holds exactly this, so a
// restart reproduces the uninterrupted run bit for bit for the same thread count.

#include <cstdint>
#include <span>
#include <vector>

#include "hotbed/bodies/body_store.h"
#include "hotbed/contact/pair_history.h"
#include "hotbed/contact/wall_history.h"
#include "hotbed/core/vec3.h"
#include "hotbed/energy/gas_energy_solver.h"
#include "hotbed/gas/gas_field.h"
#include "hotbed/neighbor/verlet_list.h"
#include "hotbed/particles/elutriated_sphere.h"
#include "hotbed/particles/particle_store.h"
#include "hotbed/stats/defluidization_forecast.h"
#include "hotbed/stats/pressure_spread.h"

namespace hotbed::sim {

struct SimulationState {
  particles::ParticleStore particles;
  bodies::BodyStore bodies;
  neighbor::VerletList neighbors;
  contact::PairHistory pairs;                 ///< aligned with neighbors' entries
  contact::WallHistory walls;                 ///< per wall slot and sphere
  std::int64_t step = 0;                      ///< DEM steps done
  double time = 0.0;                          ///< simulated time [s] = step · Δt
  std::int64_t frames_written = 0;            ///< stats frames in results.h5
  std::int64_t snapshots_written = 0;         ///< snapshots in results.h5
  std::int64_t pressure_samples_written = 0;  ///< ΔP samples in results.h5 /pressure_signal/
  double merge_energy_loss = 0.0;             ///< kinetic energy lost in merges so far [J]
  std::int64_t sintered_pairs = 0;            ///< pairs whose bridge merged their bodies so far
  bool alarm_armed = true;  ///< the next rise of the defluidization index raises an alarm
  stats::PressureWindow pressure_window;  ///< ΔP/(W/A) of the last frames with gas flowing
  stats::ForecastFit forecast_fit;        ///< the defluidization index's trend since gas-on
  /// Since the last stats frame: durations of the sphere–sphere contacts that ended [s], and
  /// f_rep,max = kn δmax of the bridged contacts judged [N].
  std::vector<double> ended_contact_times, judged_repulsion;
  /// Spheres that left through the open top, in the order they left (sim/elutriation.h).
  std::vector<particles::ElutriatedSphere> elutriated;
  gas::GasField gas;  ///< no cells without gas; solved once settling has ended
  /// With energy: the gas energy ledger since gas-on, and the enthalpies at gas-on [J].
  energy::EnergyLedger energy_ledger;
  double gas_enthalpy_start = 0.0, particle_enthalpy_start = 0.0;

  explicit SimulationState(const Vec3& lo, const Vec3& hi, double skin) : neighbors(lo, hi, skin) {}

  /// Sizes the per-sphere wall history for the current particle count.
  void reset_wall_history() { walls.reset(particles.size()); }
};

}  // namespace hotbed::sim
