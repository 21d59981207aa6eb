#include "hotbed/coupling/drag_coupling.h"

#include <cstddef>

namespace hotbed::coupling {

DragCoupling::DragCoupling(const gas::GasGrid& grid, double gas_density, double gas_viscosity,
                           params::DragModel model, double voidage_floor)
    : grid_(grid),
      params_{model, gas_density, gas_viscosity, voidage_floor},
      gamma_kernel_(drag_model_entry(model).beta_per_solid_fraction) {}

bool DragCoupling::compatible(const gas::GasField& gas) const {
  return gas.grid == grid_ && gas.u.size() == grid_.x_faces() && gas.v.size() == grid_.y_faces() &&
         gas.w.size() == grid_.z_faces() && gas.voidage.size() == grid_.cells();
}

void DragCoupling::freeze(const gas::GasField& gas, particles::ParticleStore& p) const {
  const auto n = static_cast<std::ptrdiff_t>(p.size());
  const double rho = params_.gas_density;
  const double mu = params_.gas_viscosity;
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const Vec3& x = p.position[i];
    const double r = p.radius[i];
    p.velocity_sum[i] = Vec3::Zero();
    p.gas_velocity[i] = interpolate_gas_velocity(gas, x);
    if (!(r > 0.0) || above_gas(grid_, x.z())) {  // no volume or no gas: no drag
      p.drag_coefficient[i] = 0.0;
      continue;
    }
    const double eps =
        drag_voidage(interpolate_cell_field(grid_, gas.voidage, x), params_.voidage_floor);
    const double slip = (p.gas_velocity[i] - p.velocity[i]).norm();
    p.drag_coefficient[i] = gamma_kernel_(eps, slip, 2.0 * r, rho, mu) * sphere_volume(r);
  }
}

void DragCoupling::add_drag(particles::ParticleStore& p, double dt) const {
  const auto n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const Vec3& v = p.velocity[i];
    p.force[i] += p.drag_coefficient[i] * (p.gas_velocity[i] - v);
    p.velocity_sum[i] += dt * v;
  }
}

gas::MomentumExchange DragCoupling::exchange(const particles::ParticleStore& p,
                                             double interval) const {
  gas::MomentumExchange e(grid_.cells());
  const double inv_vc = 1.0 / grid_.cell_volume();
  const double inv_t = interval > 0.0 ? 1.0 / interval : 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    const Vec3 v = interval > 0.0 ? Vec3(inv_t * p.velocity_sum[i]) : p.velocity[i];
    const CellWeights w = deposit_weights(grid_, x);
    for (int j = 0; j < w.count; ++j) {
      const auto c = static_cast<std::size_t>(w.cell[j]);
      const double k = w.weight[j] * p.drag_coefficient[i] * inv_vc;
      e.coefficient[c] += k;
      e.particle_momentum_x[c] += k * v.x();
      e.particle_momentum_y[c] += k * v.y();
      e.particle_momentum_z[c] += k * v.z();
    }
  }
  return e;
}

Vec3 DragCoupling::total_drag(const particles::ParticleStore& p) const {
  Vec3 total = Vec3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i)
    total += p.drag_coefficient[i] * (p.gas_velocity[i] - p.velocity[i]);
  return total;
}

}  // namespace hotbed::coupling
