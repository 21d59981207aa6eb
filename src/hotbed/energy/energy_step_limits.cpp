#include "hotbed/energy/energy_step_limits.h"

#include <cmath>
#include <string>
#include <vector>

#include "hotbed/gas/gas_grid.h"
#include "hotbed/gas/gas_properties.h"
#include "hotbed/params/field_checks.h"

namespace hotbed::energy {

Status check_time_step(const params::CaseParams& params) {
  const params::GasParams& gp = params.gas;
  const double dt = params.numerics.cfd_time_step;
  if (!gp.enabled || !params.energy.enabled || gp.cells_x < 1 || gp.cells_y < 1 || gp.cells_z < 1)
    return {};
  const gas::GasGrid grid = gas::GasGrid::of(params);
  const double dx = grid.dx(), dz = grid.dz();
  const gas::GasProperties gas = gas::gas_properties(gp);
  const double alpha = gas.conductivity / (gas.density * gas.heat_capacity);
  if (!(dt > 0.0) || !(dx > 0.0) || !(dz > 0.0) || !(alpha > 0.0) || !std::isfinite(dt) ||
      !std::isfinite(alpha)) {
    return {};
  }
  // More than one cell thick, the gas conducts in y too.
  const double dy = grid.dy();
  const double per_dt =
      thermal_diffusion_number(alpha, 1.0, dx, dz) + (grid.three_d() ? alpha / (dy * dy) : 0.0);
  if (per_dt * dt <= kMaxThermalDiffusion) return {};
  const std::vector<FieldError> errors{
      {"numerics.cfd_time_step_s",
       "must be at most " + params::format_approx(kMaxThermalDiffusion / per_dt) +
           " s, the gas thermal diffusion limit α Δt (1/dx² + 1/dz²) ≤ 0.5 (α = k/(ρ cp) = " +
           params::format_approx(alpha) + " m²/s, dx = " + params::format_approx(dx) +
           " m, dz = " + params::format_approx(dz) + " m), got " + params::format_number(dt)}};
  return Error{"the CFD time step breaks the gas energy stability limit", errors};
}

}  // namespace hotbed::energy
