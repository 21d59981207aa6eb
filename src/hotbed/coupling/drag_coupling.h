#pragma once
// Two-way drag coupling between the spheres and the gas grid (PHYSICS.md §3, §6).
//
// At each CFD step, once the gas is solved, freeze() evaluates for every sphere i (free or a
// member of an agglomerate, with its own velocity V_i = V + ω × d_k kept in the store):
//   U_i = gas velocity at x_i (trilinear from the faces),  ε_i = Σ_c w_ic ε_c  (CIC weights),
//   ε clamped to [voidage_floor, 1] (drag_model.h),  γ_i = β_i/(1−ε_i)  (cancelled form),
//   c_i = γ_i V_p,i                                    the drag coefficient  [kg/s]
// and keeps U_i and c_i in the particle store. Each DEM sub-step of that CFD step then adds
//   f_i = c_i (U_i − V_i)                                                     [N]
// with the sphere's current velocity (so the drag relaxes the slip without the DEM step having
// to resolve the drag time m/c), and sums V_i Δt for the reaction. At the next CFD step the gas
// receives, per cell c with the same weights w_ic,
//   K_c  = Σ_i w_ic c_i / V_c                            [kg/(m³ s)]
//   KV_c = Σ_i w_ic c_i V̄_i / V_c,  V̄_i = Σ V_i Δt / T  (x, y, z)   [kg/(m² s²)]
// for the implicit gas predictor F_c = K_c (u − V̄_c): the reaction to the drag the spheres
// felt, averaged over the sub-steps. Holding c_i and U_i for one CFD step (1e-4 s, while a
// sphere moves a few % of a cell and its slip changes little) is the usual CFD-DEM practice;
// it also keeps the per-sub-step work to a multiply-add per sphere.
// On a grid one cell thick the gas has no y velocity (U_y = 0): the y component of f_i damps
// motion across the thickness and its reaction goes to the front and back plates, which hold
// the gas's y momentum at zero. More than one cell thick, the gas takes it (K V̄_y).
//
// The frozen values live in ParticleStore (drag_coefficient, gas_velocity, velocity_sum), so
// they move with the spheres when the engine reorders them and are part of the checkpoint.
// Determinism: per-sphere loops run in parallel (each writes its own entries); the cell sums
// run serially in store order.

#include <vector>

#include "hotbed/core/vec3.h"
#include "hotbed/coupling/drag_model.h"
#include "hotbed/coupling/voidage_deposition.h"
#include "hotbed/gas/gas_field.h"
#include "hotbed/gas/gas_grid.h"
#include "hotbed/params/case_params.h"
#include "hotbed/particles/particle_store.h"

namespace hotbed::coupling {

class DragCoupling {
 public:
  /// Coupling on `grid` for gas density ρ_g [kg/m³], viscosity μ_g [Pa s], the drag law
  /// `model` and the drag's voidage clamp `voidage_floor` [-].
  DragCoupling(const gas::GasGrid& grid, double gas_density, double gas_viscosity,
               params::DragModel model, double voidage_floor);

  /// True if `gas` lives on this coupling's grid with all field sizes right (a precondition
  /// of freeze).
  bool compatible(const gas::GasField& gas) const;

  /// Evaluates U_i and c_i of every sphere in `gas` (with the spheres' current velocities) into
  /// p.gas_velocity and p.drag_coefficient, and clears p.velocity_sum.
  void freeze(const gas::GasField& gas, particles::ParticleStore& p) const;

  /// One DEM sub-step of `dt` [s]: adds f_i = c_i (U_i − V_i) to p.force and V_i dt to
  /// p.velocity_sum.
  void add_drag(particles::ParticleStore& p, double dt) const;

  /// The exchange for the gas: K and K V̄ from the frozen c_i, with V̄_i = velocity_sum/`interval`
  /// [s]; `interval` 0 (no sub-step since the freeze) takes the current velocities instead.
  gas::MomentumExchange exchange(const particles::ParticleStore& p, double interval) const;

  /// Σ_i c_i (U_i − V_i) [N] with the current velocities (x, y, z): what add_drag adds.
  Vec3 total_drag(const particles::ParticleStore& p) const;

  const gas::GasGrid& grid() const { return grid_; }
  const DragParams& params() const { return params_; }

 private:
  gas::GasGrid grid_;
  DragParams params_;
  DragKernel gamma_kernel_;
};

}  // namespace hotbed::coupling
