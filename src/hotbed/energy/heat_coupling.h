#pragma once
// Two-way convective heat exchange between the spheres and the gas grid (PHYSICS.md §4),
// built like the drag coupling (coupling/drag_coupling.h): freeze per CFD step, add per DEM
// sub-step, hand the reaction to the gas at the next CFD step.
//
// At each CFD step, once the gas (and its temperature) is solved and the drag coupling has
// frozen U_i, freeze() evaluates for every sphere i (free or a member of an agglomerate):
//   T_g,i = Σ_c w_ic T_c                     gas temperature at x_i (CIC, voidage_deposition.h)
//   ε_i   = Σ_c w_ic ε_c, clamped to [voidage_floor, 1] (as the drag's)
//   Re_i  = ρ d ε_i |U_i − V_i| / μ,  Pr = cp μ / k,  Nu_i from the chosen correlation
//   G_i   = h_i A_i = Nu_i k π d_i                                                 [W/K]
// and keeps G_i, T_g,i in the particle store (heat_coefficient, gas_temperature), clearing
// heat_sum. U_i is p.gas_velocity, which DragCoupling::freeze() writes: call it first, on the
// same gas field (the order the engine uses; otherwise the slip is that of the last freeze).
// Each DEM sub-step of that CFD step then advances the temperature exactly (particle_heating.h)
//   T_i ← T_g,i + (T_i − T_g,i) exp(−G_i Δt/(m_i c_p,i)),   Q_i = m_i c_p,i ΔT_i        [J]
// and sums Q_i into heat_sum. At the next CFD step the gas loses, per cell c with the CIC
// weights w_ic at the spheres' current positions,
//   S_c = Σ_i w_ic Q_i,sum / (V_c T)          [W/m³],  T the interval the sums cover [s]
// (the source term of gas_energy_solver.h), so the heat the spheres took equals the heat the
// gas loses (Σ_c w_ic = 1), to round-off. c_p,i is the heat capacity of the sphere's material.
//
// One CFD step in the engine, in this order (the drag's pattern, sim/gas_coupling.cpp):
//   1. S = heat_uptake(p, Δt_cfd)          from the sums of the sub-steps just done (before 5
//                                          clears them; 0 at the first step: no sub-step yet)
//   2. deposit ε, GasSolver::step          u, w, ε^{n+1}, ε^n
//   3. GasEnergySolver::step(gas, S, Δt)   T_g^{n+1}
//   4. DragCoupling::freeze                U_i (p.gas_velocity)
//   5. HeatCoupling::freeze                G_i, T_g,i; heat_sum ← 0
//   then every DEM sub-step: add_drag, add_heat.
//
// The frozen values move with the spheres when the engine reorders them and are part of the
// checkpoint (ParticleStore::for_each_field). Determinism: per-sphere loops run in parallel
// (each writes its own entries); the cell sums run serially in store order.

#include <vector>

#include "hotbed/energy/nusselt.h"
#include "hotbed/gas/gas_field.h"
#include "hotbed/gas/gas_grid.h"
#include "hotbed/params/case_params.h"
#include "hotbed/particles/particle_store.h"

namespace hotbed::energy {

class HeatCoupling {
 public:
  /// Coupling on `grid` for gas density ρ_g [kg/m³], viscosity μ_g [Pa s], conductivity
  /// k_g [W/(m K)] and heat capacity cp_g [J/(kg K)], the correlation `model`, the voidage clamp
  /// `voidage_floor` [-] and the particle heat capacity c_p [J/(kg K)] of each material (indexed
  /// by ParticleStore::material).
  HeatCoupling(const gas::GasGrid& grid, double gas_density, double gas_viscosity,
               double gas_conductivity, double gas_heat_capacity, params::NusseltModel model,
               double voidage_floor, std::vector<double> particle_heat_capacity);

  /// True if `gas` lives on this coupling's grid with voidage and temperature sized right and
  /// every sphere of `p` has a material with a positive heat capacity (preconditions of freeze;
  /// a sphere whose material is out of range exchanges no heat).
  bool compatible(const gas::GasField& gas, const particles::ParticleStore& p) const;

  /// Evaluates G_i = h_i A_i and T_g,i of every sphere (slip from p.gas_velocity, frozen by the
  /// drag coupling just before, and p.velocity) into p.heat_coefficient and p.gas_temperature,
  /// and clears p.heat_sum.
  void freeze(const gas::GasField& gas, particles::ParticleStore& p) const;

  /// One DEM sub-step of `dt` [s]: the exact lumped update of p.temperature with the frozen G_i
  /// and T_g,i, and Q_i [J] added to p.heat_sum. The step's decay of each sphere
  /// (particle_heating.h lumped_heating_decay) is evaluated at the first sub-step after a
  /// freeze and kept, by sphere id, until the next freeze.
  void add_heat(particles::ParticleStore& p, double dt) const;

  /// Per cell, the heat the gas must lose [W/m³]: Σ_i w_ic heat_sum_i / (V_c `interval`), with
  /// the CIC weights at the current positions; `interval` [s] is the time the sums cover (the
  /// CFD step). All zeros when `interval` is not positive.
  std::vector<double> heat_uptake(const particles::ParticleStore& p, double interval) const;

  /// Σ_i heat_sum_i [J]: the heat the spheres took since the last freeze.
  double total_heat(const particles::ParticleStore& p) const;

  const gas::GasGrid& grid() const { return grid_; }
  const HeatTransferParams& params() const { return params_; }
  const std::vector<double>& particle_heat_capacity() const { return heat_capacity_; }

 private:
  double heat_capacity_of(int material) const;

  gas::GasGrid grid_;
  HeatTransferParams params_;
  NusseltKernel nusselt_;
  double prandtl_;
  std::vector<double> heat_capacity_;  // c_p per material [J/(kg K)]
  // The sub-step decay of each sphere by id, valid for the frozen G_i and the step decay_dt_.
  mutable std::vector<double> decay_by_id_;
  mutable double decay_dt_ = 0.0;
  mutable bool decay_valid_ = false;
};

}  // namespace hotbed::energy
