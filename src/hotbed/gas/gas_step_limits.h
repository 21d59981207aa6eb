#pragma once
// Stability numbers of the explicit parts of the gas step (gas_solver.h): advection and viscous
// terms are explicit, the drag and the pressure are implicit, so only these two limit Δt [s].
//
//   CFL        C = max over cells of (|u| Δt/dx + |v| Δt/dy + |w| Δt/dz)      ≤ 1
//                  (|u|, |v|, |w| the larger of the cell's two face values [m/s])
//   diffusion  D = ν Δt (1/dx² + 1/dy² + 1/dz²),  ν = μ/ρ [m²/s]           ≤ ½
//                  (1/dy² only for a grid more than one cell thick: one cell thick, the
//                  plates exert no friction and nothing diffuses in y)
//
// check_time_step() applies both to a case before it runs: D with the case's gas properties and
// C for the worst interstitial velocity it expects, U/ε_floor through the vertical faces
// (U the inlet superficial velocity, ε_floor the solver's voidage floor).

#include "hotbed/core/error.h"
#include "hotbed/gas/gas_field.h"
#include "hotbed/gas/gas_properties.h"
#include "hotbed/params/case_params.h"

namespace hotbed::gas {

inline constexpr double kMaxCfl = 1.0;        ///< limit on C
inline constexpr double kMaxDiffusion = 0.5;  ///< limit on D

/// The stability numbers of one gas step.
struct StepLimits {
  double cfl = 0.0;        ///< C [-]
  double diffusion = 0.0;  ///< D [-]
};

/// C and D of a step of `dt` [s] from the velocities in `field`.
StepLimits step_limits(const GasField& field, const GasProperties& gas, double dt);

/// For the case validator: an Error naming `numerics.cfd_time_step_s`, its value and the limit
/// when numerics.cfd_time_step breaks D ≤ ½ or C ≤ 1 (C estimated with U/ε_floor). OK when the
/// gas is off or the grid, step or properties are not positive (other rules report those).
Status check_time_step(const params::CaseParams& params);

}  // namespace hotbed::gas
