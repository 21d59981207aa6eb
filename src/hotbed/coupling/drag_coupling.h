#pragma once
// Two-way drag coupling between the spheres and the gas grid (PHYSICS.md §3, §6).
//
// Each DEM sub-step, with the gas frozen at its last solution, for every sphere i (free or a
// member of an agglomerate, with its own velocity V_i = V + ω × d_k kept in the store):
//   U_i = gas velocity at x_i (bilinear from the faces),  ε_i = Σ_c w_ic ε_c  (CIC weights),
//   ε clamped to [voidage_floor, 1] (drag_model.h),  γ_i = β_i/(1−ε_i)  (cancelled form),
//   f_i = γ_i V_p,i (U_i − V_i)  added to force[i]                                   [N]
// and the reaction for the gas is accumulated per cell c with the same weights w_ic:
//   K_c  += Σ_i w_ic γ_i V_p,i / V_c · Δw               [kg/(m³ s)]
//   KV_c += Σ_i w_ic γ_i V_p,i V_i / V_c · Δw           (x and z)   [kg/(m² s²)]
// Δw the sub-step's weight (its Δt). take_exchange() returns Σ Δw (·)/Σ Δw, the time average
// since the last take, for the implicit gas predictor F_c = K_c (u − V̄_c), V̄_c = KV_c/K_c.
// Momentum: Σ_c V_c (K_c U − KV_c) = Σ_i f_i for a uniform gas velocity U (equal and opposite).
// The y component of f_i (the gas has no y velocity; U_y = 0) damps motion across the
// thickness; its reaction goes to the front and back plates, the 2-D gas has no y momentum.
//
// Determinism: the per-sphere part runs in parallel (each sphere writes only its own
// entries); the cell sums then run serially in store order, so results do not depend on the
// number of threads or their schedule. The accumulators are state a restart must restore.

#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/core/vec3.h"
#include "hotbed/coupling/drag_model.h"
#include "hotbed/coupling/voidage_deposition.h"
#include "hotbed/gas/gas_field.h"
#include "hotbed/gas/gas_grid.h"
#include "hotbed/params/case_params.h"
#include "hotbed/particles/particle_store.h"

namespace hotbed::coupling {

/// The time-weighted sums of the exchange since the last take (checkpointed for restarts).
struct DragAccumulator {
  std::vector<double> k;    ///< Σ Δw K_c per cell [kg/(m³ s) · weight]
  std::vector<double> kvx;  ///< Σ Δw (K V̄_x)_c per cell [kg/(m² s²) · weight]
  std::vector<double> kvz;  ///< Σ Δw (K V̄_z)_c per cell [kg/(m² s²) · weight]
  double weight = 0.0;      ///< Σ Δw [s, or whatever unit the caller weights in]
};

class DragCoupling {
 public:
  /// Coupling on `grid` for gas density ρ_g [kg/m³], viscosity μ_g [Pa s], the drag law
  /// `model` and the drag's voidage clamp `voidage_floor` [-].
  DragCoupling(const gas::GasGrid& grid, double gas_density, double gas_viscosity,
               params::DragModel model, double voidage_floor);

  /// True if `gas` lives on this coupling's grid with all field sizes right (a precondition
  /// of add_drag and exchange_now).
  bool compatible(const gas::GasField& gas) const;

  /// One DEM sub-step: adds the drag of `frozen_gas` to p.force of every sphere and
  /// accumulates the gas reaction with weight `dt_weight` (> 0, typically the DEM Δt [s]).
  void add_drag(const gas::GasField& frozen_gas, particles::ParticleStore& p, double dt_weight);

  /// The exchange averaged over the sub-steps since the last take (weights dt_weight); zeros
  /// if none. Resets the accumulators.
  gas::MomentumExchange take_exchange();

  /// Clears the accumulators (and the last-step total).
  void reset();

  /// The exchange of the current state in one shot (for the first gas step); forces and
  /// accumulators untouched.
  gas::MomentumExchange exchange_now(const gas::GasField& gas,
                                     const particles::ParticleStore& p) const;

  /// Σ_i f_i [N] of the last add_drag (x, y, z).
  Vec3 total_drag_last_step() const { return total_drag_last_step_; }

  /// The accumulated sums, for checkpoints.
  const DragAccumulator& accumulator() const { return acc_; }

  /// Restores sums saved from accumulator(); refuses vectors of the wrong size or a negative
  /// or non-finite weight.
  Status set_accumulator(DragAccumulator acc);

  const gas::GasGrid& grid() const { return grid_; }
  const DragParams& params() const { return params_; }

 private:
  /// Per-sphere result of the parallel part.
  struct SphereDrag {
    CellWeights weights;
    double coefficient;  ///< γ V_p / V_c [kg/(m³ s) · m³/m³]
    Vec3 force;          ///< f [N]
  };

  void compute_sphere_drag(const gas::GasField& gas, const particles::ParticleStore& p,
                           std::vector<SphereDrag>& out) const;

  gas::GasGrid grid_;
  DragParams params_;
  DragKernel gamma_kernel_;
  DragAccumulator acc_;
  Vec3 total_drag_last_step_ = Vec3::Zero();
  std::vector<SphereDrag> scratch_;
};

}  // namespace hotbed::coupling
