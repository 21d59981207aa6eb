#pragma once
// The CFD side of a CFD-DEM step (DESIGN.md §2): every CFD step of Δt_cfd = n_sub Δt_dem
//   1. ε_old ← ε; ε ← the particles' volumes deposited on the cells (cloud in cell);
//   2. the gas momentum and pressure are solved with the particles' drag implicit: K and K V̄
//      are the time averages over the DEM sub-steps of the previous CFD step (exchange_now()
//      of the current particles for the first gas step);
//   3. the n_sub DEM sub-steps that follow see the frozen gas field: each adds the drag of
//      every sphere (free or member, with its own velocity) and accumulates the reaction.
// The gas is switched on when the settling phase ends; everything that evolves (the field and
// the drag accumulator) lives in SimulationState, so a checkpoint restarts bit for bit.

#include "hotbed/core/error.h"
#include "hotbed/coupling/drag_coupling.h"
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
  /// One CFD step (1 and 2 above); the DEM sub-steps then take `this` as their forcing.
  Status gas_step(SimulationState& s);
  /// Adds the drag of the frozen field to every sphere and accumulates its reaction.
  void add_forces(particles::ParticleStore& p) override;

  /// ΔP [Pa] inlet to outlet, net of the gas head.
  double pressure_drop(const SimulationState& s) const { return solver_.pressure_drop(s.gas); }
  const gas::GasSolver& solver() const { return solver_; }

  /// Copies the drag accumulator into the state (before a checkpoint).
  void save(SimulationState& s) const { s.drag_sum = drag_.accumulator(); }
  /// Takes the accumulator back from a state read from a checkpoint; the sub-steps that follow
  /// see its gas field.
  Status restore(const SimulationState& s);

 private:
  gas::GasSolver solver_;
  coupling::DragCoupling drag_;
  double cfd_dt_;
  double dem_dt_;
  const gas::GasField* frozen_ = nullptr;  ///< the field the current sub-steps see
};

}  // namespace hotbed::sim
