#include "hotbed/gas/gas_step_limits.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "hotbed/gas/gas_grid.h"
#include "hotbed/params/field_checks.h"

namespace hotbed::gas {
namespace {

// 1/dx² + 1/dz², and + 1/dy² for a grid more than one cell thick [1/m²].
double inverse_squares(const GasGrid& g) {
  const double dx = g.dx(), dy = g.dy(), dz = g.dz();
  const double xz = 1.0 / (dx * dx) + 1.0 / (dz * dz);
  return g.three_d() ? xz + 1.0 / (dy * dy) : xz;
}

}  // namespace

StepLimits step_limits(const GasField& field, const GasProperties& gas, double dt) {
  const GasGrid& g = field.grid;
  const double dx = g.dx(), dy = g.dy(), dz = g.dz();
  StepLimits s;
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const double u = std::max(std::abs(field.u[g.x_face(i, j, k)]),
                                  std::abs(field.u[g.x_face(i + 1, j, k)]));
        const double v = std::max(std::abs(field.v[g.y_face(i, j, k)]),
                                  std::abs(field.v[g.y_face(i, j + 1, k)]));
        const double w = std::max(std::abs(field.w[g.z_face(i, j, k)]),
                                  std::abs(field.w[g.z_face(i, j, k + 1)]));
        s.cfl = std::max(s.cfl, u * dt / dx + w * dt / dz + v * dt / dy);
      }
    }
  }
  s.diffusion = gas.kinematic_viscosity() * dt * inverse_squares(g);
  return s;
}

Status check_time_step(const params::CaseParams& params) {
  const params::GasParams& gp = params.gas;
  const double dt = params.numerics.cfd_time_step;
  if (!gp.enabled || gp.cells_x < 1 || gp.cells_y < 1 || gp.cells_z < 1) return {};
  const GasGrid grid = GasGrid::of(params);
  const double dx = grid.dx(), dz = grid.dz();
  const GasProperties gas = gas_properties(gp);
  const double nu = gas.kinematic_viscosity();
  const double floor = gp.voidage_floor;
  if (!(dt > 0.0) || !(dx > 0.0) || !(dz > 0.0) || !(nu > 0.0) || !(floor > 0.0) ||
      !std::isfinite(dt) || !std::isfinite(nu)) {
    return {};
  }
  const std::string field = "numerics.cfd_time_step_s";
  std::vector<FieldError> errors;
  const double per_dt = nu * inverse_squares(grid);
  if (per_dt * dt > kMaxDiffusion) {
    errors.push_back(
        {field, "must be at most " + params::format_approx(kMaxDiffusion / per_dt) +
                    " s, the gas diffusion limit ν Δt (1/dx² + " +
                    (grid.three_d() ? "1/dy² + " : "") +
                    "1/dz²) ≤ 0.5 (ν = " + params::format_approx(nu) +
                    " m²/s, dx = " + params::format_approx(dx) + " m, " +
                    (grid.three_d() ? "dy = " + params::format_approx(grid.dy()) + " m, " : "") +
                    "dz = " + params::format_approx(dz) + " m), got " + params::format_number(dt)});
  }
  const double w_max = std::abs(gp.inlet_superficial_velocity) / floor;
  if (w_max * dt / dz > kMaxCfl) {
    errors.push_back({field, "must be at most " + params::format_approx(kMaxCfl * dz / w_max) +
                                 " s, the gas CFL limit U Δt/(ε_floor dz) ≤ 1 (U = " +
                                 params::format_number(gp.inlet_superficial_velocity) +
                                 " m/s, ε_floor = " + params::format_number(floor) +
                                 ", dz = " + params::format_approx(dz) + " m), got " +
                                 params::format_number(dt)});
  }
  if (!errors.empty()) return Error{"the CFD time step breaks a gas stability limit", errors};
  return {};
}

}  // namespace hotbed::gas
