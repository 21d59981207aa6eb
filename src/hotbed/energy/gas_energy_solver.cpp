#include "hotbed/energy/gas_energy_solver.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "hotbed/gas/gas_properties.h"
#include "hotbed/params/field_checks.h"

namespace hotbed::energy {
namespace {

// Relative tolerance on ε_f w A_z = U A_z at the inlet: the gas solver sets w = U/ε_f there,
// so the product is U to an ulp; anything else is a field from another inlet velocity.
constexpr double kInletTolerance = 1e-9;

GasEnergySolver from_case(const params::CaseParams& p) {
  const gas::GasProperties gas = gas::gas_properties(p.gas);
  return GasEnergySolver(gas::GasGrid::of(p), gas.density, gas.heat_capacity, gas.conductivity,
                         p.gas.inlet_superficial_velocity, p.gas.inlet_temperature,
                         p.gas.voidage_floor);
}

}  // namespace

GasEnergySolver::GasEnergySolver(const params::CaseParams& params)
    : GasEnergySolver(from_case(params)) {}

GasEnergySolver::GasEnergySolver(const gas::GasGrid& grid, double gas_density,
                                 double gas_heat_capacity, double gas_conductivity,
                                 double inlet_superficial_velocity, double inlet_temperature,
                                 double voidage_floor)
    : grid_(grid),
      rho_cp_(gas_density * gas_heat_capacity),
      conductivity_(gas_conductivity),
      inlet_velocity_(inlet_superficial_velocity),
      inlet_temperature_(inlet_temperature),
      voidage_floor_(voidage_floor),
      rate_(grid.cells(), 0.0),
      t_next_(grid.cells(), 0.0) {
  flux_.resize(grid);
}

double GasEnergySolver::gas_enthalpy(const gas::GasField& f) const {
  const double v = grid_.cell_volume();
  double h = 0.0;
  for (std::size_t c = 0; c < f.temperature.size(); ++c)
    h += rho_cp_ * solver_voidage(f.voidage[c], voidage_floor_) * f.temperature[c] * v;
  return h;
}

Status GasEnergySolver::step(gas::GasField& f, const std::vector<double>& uptake, double dt) {
  const gas::GasGrid& g = grid_;
  const std::string cells =
      std::to_string(g.nx) + " x " + std::to_string(g.ny) + " x " + std::to_string(g.nz);
  if (g.nx < 1 || g.ny < 1 || g.nz < 1) {
    return Error{"gas grid must have at least one cell in x, y and z, got " + cells};
  }
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    return Error{"gas energy time step must be positive and finite, got " +
                 params::format_number(dt)};
  }
  if (f.grid != g || f.u.size() != g.x_faces() || f.v.size() != g.y_faces() ||
      f.w.size() != g.z_faces() || f.voidage.size() != g.cells() ||
      f.voidage_old.size() != g.cells() || f.temperature.size() != g.cells()) {
    return Error{"gas field does not match the energy solver's grid of " + cells + " cells"};
  }
  const bool particles = !uptake.empty();
  if (particles && uptake.size() != g.cells()) {
    return Error{"particle heat uptake must have one value per gas cell (" +
                 std::to_string(g.cells()) + "), got " + std::to_string(uptake.size())};
  }

  gas_face_fluxes(f, voidage_floor_, flux_);
  const double area_x = g.dz() * g.dy(), area_y = g.dx() * g.dz(), area_z = g.dx() * g.dy();
  const std::size_t layer = g.layer_cells();  // z-faces and cells of one layer
  if (!inlet_profile_.empty() && inlet_profile_.size() != layer) {
    return Error{"inlet profile must have one velocity per distributor face (" +
                 std::to_string(layer) + "), got " + std::to_string(inlet_profile_.size())};
  }
  // U A_z through distributor face c [m³/s].
  const auto inlet_flux_of = [&](std::size_t c) {
    return (inlet_profile_.empty() ? inlet_velocity_ : inlet_profile_[c]) * area_z;
  };
  for (std::size_t c = 0; c < layer; ++c) {
    const double fz = flux_.z[c];
    const double inlet_flux = inlet_flux_of(c);
    if (!(std::abs(fz - inlet_flux) <= kInletTolerance * std::abs(inlet_flux))) {
      return Error{"gas field's inlet flux ε_f w A = " + params::format_number(fz) +
                   " m³/s at face " + std::to_string(c) +
                   " is not U A = " + params::format_number(inlet_flux) + " m³/s (U = " +
                   params::format_number(inlet_flux / area_z) + " m/s): not a step of this inlet"};
    }
  }

  const std::vector<double>& t = f.temperature;
  const double rc = rho_cp_, k = conductivity_;
  // ε_f-free conductances [W/K]
  const double gx = k * area_x / g.dx(), gy = k * area_y / g.dy(), gz = k * area_z / g.dz();
  std::fill(rate_.begin(), rate_.end(), 0.0);
  // Φ [W] from cell a to cell b through a face of volume flux F (a → b positive), upwind.
  const auto exchange = [&](std::size_t a, std::size_t b, double flux, double eps_f,
                            double conductance) {
    const double t_up = flux > 0.0 ? t[a] : t[b];
    const double phi = rc * flux * t_up - eps_f * conductance * (t[b] - t[a]);
    rate_[a] -= phi;
    rate_[b] += phi;
  };
  // Interior x-faces: a = (i−1, j, k) on the −x side, b = (i, j, k) on the +x side.
  for (int kk = 0; kk < g.nz; ++kk) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 1; i < g.nx; ++i) {
        const std::size_t fu = g.x_face(i, j, kk);
        exchange(g.cell(i - 1, j, kk), g.cell(i, j, kk), flux_.x[fu], flux_.eps_x[fu], gx);
      }
    }
  }
  // Interior y-faces (none one cell thick): a = (i, j−1, k) in front, b = (i, j, k) behind.
  for (int kk = 0; kk < g.nz; ++kk) {
    for (int j = 1; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t fv = g.y_face(i, j, kk);
        exchange(g.cell(i, j - 1, kk), g.cell(i, j, kk), flux_.y[fv], flux_.eps_y[fv], gy);
      }
    }
  }
  // Interior z-faces: a = (i, j, k−1) below, b = (i, j, k) above.
  for (int kk = 1; kk < g.nz; ++kk) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t fw = g.z_face(i, j, kk);
        exchange(g.cell(i, j, kk - 1), g.cell(i, j, kk), flux_.z[fw], flux_.eps_z[fw], gz);
      }
    }
  }
  EnergyLedger step_ledger;
  // Inlet: U A_z at T_in into the bottom layer; outlet: the top layer's T with the signed flux.
  const std::size_t top_layer = layer * static_cast<std::size_t>(g.nz - 1);
  const std::size_t outlet_faces = layer * static_cast<std::size_t>(g.nz);
  for (std::size_t c = 0; c < layer; ++c) {
    const double phi_in = rc * inlet_flux_of(c) * inlet_temperature_;
    rate_[c] += phi_in;
    step_ledger.inflow_j += phi_in * dt;
    const std::size_t top = top_layer + c;
    const double phi_out = rc * flux_.z[outlet_faces + c] * t[top];
    rate_[top] -= phi_out;
    step_ledger.outflow_j += phi_out * dt;
  }
  // ε^{n+1} T^{n+1} = ε^n T^n + Δt (rate/V − S)/(ρ cp).
  const double v = g.cell_volume();
  const double dt_per_rc = dt / rc;
  for (std::size_t c = 0; c < g.cells(); ++c) {
    const double s = particles ? uptake[c] : 0.0;
    step_ledger.to_particles_j += s * v * dt;
    const double stored =
        solver_voidage(f.voidage_old[c], voidage_floor_) * t[c] + dt_per_rc * (rate_[c] / v - s);
    t_next_[c] = stored / solver_voidage(f.voidage[c], voidage_floor_);
    if (!std::isfinite(t_next_[c])) {
      return Error{"gas temperature is not finite in cell " + std::to_string(c) +
                   " (non-finite voidage, uptake or velocity?)"};
    }
  }
  std::copy(t_next_.begin(), t_next_.end(), f.temperature.begin());
  last_step_ = step_ledger;
  ledger_.inflow_j += step_ledger.inflow_j;
  ledger_.outflow_j += step_ledger.outflow_j;
  ledger_.to_particles_j += step_ledger.to_particles_j;
  return {};
}

}  // namespace hotbed::energy
