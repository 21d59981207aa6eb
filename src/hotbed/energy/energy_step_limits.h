#pragma once
// Stability of the explicit gas energy step (gas_energy_solver.h). Upwind advection is limited
// by the gas CFL number, which gas_step_limits.h already bounds (C ≤ 1 with the same fluxes);
// the conduction adds
//
//   D_T = α Δt (1/dx² + 1/dz²) ≤ ½,   α = k/(ρ cp)   thermal diffusivity of the gas [m²/s]
//   (+ α Δt/dy² on a grid more than one cell thick)
//
// (the positivity bound of the explicit 5-point scheme for a uniform ε; with ε varying between
// cells the bound is sharper by up to max ε_f/ε_c). The paper case: α = 1.75e-5 m²/s,
// dx = dz = 3 mm, Δt = 1e-4 s gives D_T = 3.9e-4 (the limit is at Δt = 0.129 s).

#include "hotbed/core/error.h"
#include "hotbed/params/case_params.h"

namespace hotbed::energy {

inline constexpr double kMaxThermalDiffusion = 0.5;  ///< limit on D_T

/// D_T = α Δt (1/dx² + 1/dz²) [-] for α [m²/s], Δt [s], dx, dz [m].
inline double thermal_diffusion_number(double alpha, double dt, double dx, double dz) {
  return alpha * dt * (1.0 / (dx * dx) + 1.0 / (dz * dz));
}

/// For the case validator: an Error naming `numerics.cfd_time_step_s`, its value and the limit
/// when numerics.cfd_time_step breaks D_T ≤ ½ (α from gas_properties(gas)). OK when the gas or
/// the energy equation is off, or the grid, step or properties are not positive (other rules
/// report those).
Status check_time_step(const params::CaseParams& params);

}  // namespace hotbed::energy
