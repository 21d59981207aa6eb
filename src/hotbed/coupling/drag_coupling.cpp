#include "hotbed/coupling/drag_coupling.h"

#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

namespace hotbed::coupling {

namespace {

/// Adds Δw w_j c (and times V_x, V_z) of every sphere to the cell sums, in store order.
template <typename SphereDragT>
void accumulate(const std::vector<SphereDragT>& drag, const particles::ParticleStore& p,
                double dt_weight, std::vector<double>& k, std::vector<double>& kvx,
                std::vector<double>& kvz) {
  for (std::size_t i = 0; i < drag.size(); ++i) {
    const SphereDragT& s = drag[i];
    const Vec3& v = p.velocity[i];
    for (int j = 0; j < 4; ++j) {
      const std::size_t c = static_cast<std::size_t>(s.weights.cell[j]);
      const double kw = s.weights.weight[j] * s.coefficient * dt_weight;
      k[c] += kw;
      kvx[c] += kw * v.x();
      kvz[c] += kw * v.z();
    }
  }
}

}  // namespace

DragCoupling::DragCoupling(const gas::GasGrid& grid, double gas_density, double gas_viscosity,
                           params::DragModel model, double voidage_floor)
    : grid_(grid),
      params_{model, gas_density, gas_viscosity, voidage_floor},
      gamma_kernel_(drag_model_entry(model).beta_per_solid_fraction) {
  reset();
}

bool DragCoupling::compatible(const gas::GasField& gas) const {
  return gas.grid.nx == grid_.nx && gas.grid.nz == grid_.nz && gas.grid.width == grid_.width &&
         gas.grid.height == grid_.height && gas.grid.thickness == grid_.thickness &&
         gas.u.size() == grid_.x_faces() && gas.w.size() == grid_.z_faces() &&
         gas.voidage.size() == grid_.cells();
}

void DragCoupling::compute_sphere_drag(const gas::GasField& gas, const particles::ParticleStore& p,
                                       std::vector<SphereDrag>& out) const {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
  out.resize(p.size());
  const double inv_vc = 1.0 / grid_.cell_volume();
  const double rho = params_.gas_density;
  const double mu = params_.gas_viscosity;
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const Vec3& x = p.position[i];
    SphereDrag& s = out[i];
    s.weights = deposit_weights(grid_, x.x(), x.z());
    const double r = p.radius[i];
    if (!(r > 0.0)) {  // no volume, no drag (and no 1/d²)
      s.coefficient = 0.0;
      s.force = Vec3::Zero();
      continue;
    }
    double eps_cell = 0.0;
    for (int j = 0; j < 4; ++j) {
      eps_cell += s.weights.weight[j] * gas.voidage[static_cast<std::size_t>(s.weights.cell[j])];
    }
    const double eps = drag_voidage(eps_cell, params_.voidage_floor);
    const Vec3 slip = interpolate_gas_velocity(gas, x.x(), x.z()) - p.velocity[i];
    const double vp = sphere_volume(r);
    const double gamma = gamma_kernel_(eps, slip.norm(), 2.0 * r, rho, mu);
    s.coefficient = gamma * vp * inv_vc;
    s.force = drag_force(gamma, vp, slip);
  }
}

void DragCoupling::add_drag(const gas::GasField& frozen_gas, particles::ParticleStore& p,
                            double dt_weight) {
  compute_sphere_drag(frozen_gas, p, scratch_);
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) p.force[i] += scratch_[i].force;

  Vec3 total = Vec3::Zero();
  for (const SphereDrag& s : scratch_) total += s.force;
  total_drag_last_step_ = total;

  accumulate(scratch_, p, dt_weight, acc_.k, acc_.kvx, acc_.kvz);
  acc_.weight += dt_weight;
}

gas::MomentumExchange DragCoupling::take_exchange() {
  gas::MomentumExchange e(grid_.cells());
  if (acc_.weight > 0.0) {
    const double inv = 1.0 / acc_.weight;
    for (std::size_t c = 0; c < grid_.cells(); ++c) {
      e.coefficient[c] = acc_.k[c] * inv;
      e.particle_momentum_x[c] = acc_.kvx[c] * inv;
      e.particle_momentum_z[c] = acc_.kvz[c] * inv;
    }
  }
  const Vec3 last = total_drag_last_step_;
  reset();
  total_drag_last_step_ = last;  // a diagnostic of the last step, not part of the average
  return e;
}

void DragCoupling::reset() {
  acc_.k.assign(grid_.cells(), 0.0);
  acc_.kvx.assign(grid_.cells(), 0.0);
  acc_.kvz.assign(grid_.cells(), 0.0);
  acc_.weight = 0.0;
  total_drag_last_step_ = Vec3::Zero();
}

gas::MomentumExchange DragCoupling::exchange_now(const gas::GasField& gas,
                                                 const particles::ParticleStore& p) const {
  std::vector<SphereDrag> drag;
  compute_sphere_drag(gas, p, drag);
  gas::MomentumExchange e(grid_.cells());
  accumulate(drag, p, 1.0, e.coefficient, e.particle_momentum_x, e.particle_momentum_z);
  return e;
}

Status DragCoupling::set_accumulator(DragAccumulator acc) {
  const std::size_t n = grid_.cells();
  if (acc.k.size() != n || acc.kvx.size() != n || acc.kvz.size() != n) {
    return Error{"drag accumulator: expected " + std::to_string(n) + " cells, got k " +
                 std::to_string(acc.k.size()) + ", kvx " + std::to_string(acc.kvx.size()) +
                 ", kvz " + std::to_string(acc.kvz.size())};
  }
  if (!std::isfinite(acc.weight) || acc.weight < 0.0) {
    return Error{"drag accumulator: weight must be finite and >= 0, got " +
                 std::to_string(acc.weight)};
  }
  acc_ = std::move(acc);
  return {};
}

}  // namespace hotbed::coupling
