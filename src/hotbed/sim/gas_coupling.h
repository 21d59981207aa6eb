#pragma once
// The CFD side of a CFD-DEM step (DESIGN.md §2): every CFD step of Δt_cfd = n_sub Δt_dem
//   1. ε_old ← ε; ε ← the particles' volumes deposited on the cells (cloud in cell);
//   2. the gas momentum and pressure are solved with the particles' drag implicit: K and K V̄
//      from the drag coefficients of the previous CFD step and the spheres' mean velocities
//      over its sub-steps (for the first gas step: coefficients of the gas at rest, current
//      velocities);
//   3. with energy: the gas temperature is advanced with the heat the spheres took over the
//      previous CFD step (energy/gas_energy_solver.h, energy/heat_coupling.h);
//   4. the drag coefficient and gas velocity at every sphere are frozen from the new field, then
//      (with energy) its heat conductance h A and the gas temperature there;
//   5. the n_sub DEM sub-steps that follow add each sphere's drag c (U − v) with its current v
//      and heat it exactly over the sub-step towards the frozen gas temperature.
// The gas is switched on when the settling phase ends. Everything that evolves is in
// SimulationState (the field, and the frozen drag in the particle store), so a checkpoint
// restarts bit for bit.

#include <optional>
#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/coupling/drag_coupling.h"
#include "hotbed/energy/gas_energy_solver.h"
#include "hotbed/energy/heat_coupling.h"
#include "hotbed/gas/gas_solver.h"
#include "hotbed/params/case_params.h"
#include "hotbed/sim/dem_stepper.h"
#include "hotbed/sim/simulation_state.h"

namespace hotbed::sim {

class GasCoupling : public ParticleForcing {
 public:
  explicit GasCoupling(const params::CaseParams& p);

  /// Allocates s.gas at rest with the inlet flow and deposits the current voidage into it.
  void allocate(SimulationState& s) const;
  /// Deposits the particles' voidage into s.gas.voidage (statistics while the gas is off).
  void deposit(SimulationState& s) const;
  /// One CFD step (1–4 above) from `since_gas_on` [s] after gas-on; `first` for the step that
  /// switches the gas on. The inlet velocity is the ramp's at the step's end (gas/inlet_ramp.h),
  /// with the jet's orifice at its own velocity while it blows (gas/inlet_jet.h).
  Status gas_step(SimulationState& s, bool first, double since_gas_on);
  /// Step 5: adds every sphere's frozen drag (and heat) for one DEM sub-step.
  void add_forces(particles::ParticleStore& p) override;

  /// Wall-clock seconds spent so far in the gas solve and in the coupling (voidage, freezing
  /// and adding the drag, the exchange); the rest of a run's time is DEM and output.
  double gas_seconds() const { return gas_seconds_; }
  double coupling_seconds() const { return coupling_seconds_; }
  /// Wall-clock seconds in the gas energy solve and the gas–particle heat exchange.
  double heat_seconds() const { return heat_seconds_; }

  /// With energy: the gas energy ledger since the run began (restored from the state's copy).
  bool has_energy() const { return energy_.has_value(); }
  void restore_ledger(const energy::EnergyLedger& ledger) { energy_->set_ledger(ledger); }
  const energy::EnergyLedger& ledger() const { return energy_->ledger(); }
  /// H_gas [J] of the field, as the energy scheme stores it.
  double gas_enthalpy(const SimulationState& s) const { return energy_->gas_enthalpy(s.gas); }
  /// Σ m c_p T of the spheres [J].
  double particle_enthalpy(const SimulationState& s) const;

  /// ΔP [Pa] inlet to outlet, net of the gas head.
  double pressure_drop(const SimulationState& s) const { return solver_.pressure_drop(s.gas); }
  const gas::GasSolver& solver() const { return solver_; }
  /// U [m/s] the distributor gave in the latest gas step.
  double inlet_velocity() const { return solver_.settings().inlet_superficial_velocity; }

 private:
  gas::GasSolver solver_;
  coupling::DragCoupling drag_;
  std::optional<energy::GasEnergySolver> energy_;
  std::optional<energy::HeatCoupling> heat_;
  double cfd_dt_;
  double dem_dt_;
  double full_inlet_velocity_;  ///< U [m/s]
  double inlet_ramp_;           ///< t_ramp [s]
  params::InletJetParams jet_;
  std::vector<std::size_t> jet_faces_;  ///< distributor faces under the jet's orifice
  params::VoidageModel voidage_model_;
  double gas_seconds_ = 0.0;
  double coupling_seconds_ = 0.0;
  double heat_seconds_ = 0.0;

  /// The jet's profile at `since_gas_on` [s] over the inlet's `inlet` [m/s], or none.
  void set_jet(double inlet, double since_gas_on);
};

}  // namespace hotbed::sim
