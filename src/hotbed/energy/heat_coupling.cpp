#include "hotbed/energy/heat_coupling.h"

#include <cstddef>
#include <utility>

#include "hotbed/coupling/drag_model.h"
#include "hotbed/coupling/voidage_deposition.h"
#include "hotbed/energy/particle_heating.h"

namespace hotbed::energy {
namespace {

// Below this many spheres the per-sphere loops run serially: a parallel region (even one with
// a false `if` clause) costs far more than the work of a few hundred spheres, and a single test
// sphere is stepped millions of times. The result is the same either way.
constexpr std::ptrdiff_t kParallelMinSpheres = 512;

// body(i) for i = 0…n−1; each call writes only sphere i's entries.
template <typename Body>
void for_each_sphere(std::ptrdiff_t n, const Body& body) {
  if (n < kParallelMinSpheres) {
    for (std::ptrdiff_t i = 0; i < n; ++i) body(i);
    return;
  }
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) body(i);
}

}  // namespace

HeatCoupling::HeatCoupling(const gas::GasGrid& grid, double gas_density, double gas_viscosity,
                           double gas_conductivity, double gas_heat_capacity,
                           params::NusseltModel model, double voidage_floor,
                           std::vector<double> particle_heat_capacity)
    : grid_(grid),
      params_{.model = model,
              .gas_density = gas_density,
              .gas_viscosity = gas_viscosity,
              .gas_conductivity = gas_conductivity,
              .gas_heat_capacity = gas_heat_capacity,
              .voidage_floor = voidage_floor},
      nusselt_(nusselt_model_entry(model).nusselt),
      prandtl_(prandtl(gas_heat_capacity, gas_viscosity, gas_conductivity)),
      heat_capacity_(std::move(particle_heat_capacity)) {}

double HeatCoupling::heat_capacity_of(int material) const {
  if (material < 0 || static_cast<std::size_t>(material) >= heat_capacity_.size()) return 0.0;
  return heat_capacity_[static_cast<std::size_t>(material)];
}

bool HeatCoupling::compatible(const gas::GasField& gas, const particles::ParticleStore& p) const {
  const bool grid_ok = gas.grid == grid_ && gas.voidage.size() == grid_.cells() &&
                       gas.temperature.size() == grid_.cells();
  if (!grid_ok) return false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(heat_capacity_of(p.material[i]) > 0.0)) return false;
  }
  return true;
}

void HeatCoupling::freeze(const gas::GasField& gas, particles::ParticleStore& p) const {
  const auto n = static_cast<std::ptrdiff_t>(p.size());
  const double rho = params_.gas_density;
  const double mu = params_.gas_viscosity;
  const double k = params_.gas_conductivity;
  decay_valid_ = false;  // new conductances: the sub-step decays follow
  for_each_sphere(n, [&](std::ptrdiff_t i) {
    const Vec3& x = p.position[i];
    const double d = 2.0 * p.radius[i];
    p.heat_sum[i] = 0.0;
    p.gas_temperature[i] = coupling::interpolate_cell_field(grid_, gas.temperature, x);
    // No surface, no heat capacity or no gas around it: no exchange.
    if (!(d > 0.0) || !(heat_capacity_of(p.material[i]) > 0.0) ||
        coupling::above_gas(grid_, x.z())) {
      p.heat_coefficient[i] = 0.0;
      return;
    }
    const double eps = coupling::drag_voidage(
        coupling::interpolate_cell_field(grid_, gas.voidage, x), params_.voidage_floor);
    const double slip = (p.gas_velocity[i] - p.velocity[i]).norm();
    const double nu = nusselt_(eps, heat_reynolds(eps, slip, d, rho, mu), prandtl_);
    p.heat_coefficient[i] = sphere_conductance(nu, k, d);
  });
}

void HeatCoupling::add_heat(particles::ParticleStore& p, double dt) const {
  const auto n = static_cast<std::ptrdiff_t>(p.size());
  if (!decay_valid_ || decay_dt_ != dt) {
    decay_by_id_.assign(p.id_bound(), -1.0);
    for_each_sphere(n, [&](std::ptrdiff_t i) {
      const double capacity = p.mass[i] * heat_capacity_of(p.material[i]);  // m c_p [J/K]
      decay_by_id_[p.id[i]] = lumped_heating_decay(p.heat_coefficient[i], capacity, dt);
    });
    decay_dt_ = dt;
    decay_valid_ = true;
  }
  for_each_sphere(n, [&](std::ptrdiff_t i) {
    const double capacity = p.mass[i] * heat_capacity_of(p.material[i]);  // m c_p [J/K]
    const LumpedHeating s = lumped_heating_step_with(p.temperature[i], p.gas_temperature[i],
                                                     capacity, decay_by_id_[p.id[i]]);
    p.temperature[i] = s.temperature;
    p.heat_sum[i] += s.heat;
  });
}

std::vector<double> HeatCoupling::heat_uptake(const particles::ParticleStore& p,
                                              double interval) const {
  std::vector<double> uptake(grid_.cells(), 0.0);
  if (!(interval > 0.0)) return uptake;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    const coupling::CellWeights w = coupling::deposit_weights(grid_, x);
    for (int j = 0; j < w.count; ++j)
      uptake[static_cast<std::size_t>(w.cell[j])] += w.weight[j] * p.heat_sum[i];
  }
  const double scale = 1.0 / (grid_.cell_volume() * interval);
  for (double& s : uptake) s *= scale;
  return uptake;
}

double HeatCoupling::total_heat(const particles::ParticleStore& p) const {
  double total = 0.0;
  for (double q : p.heat_sum) total += q;
  return total;
}

}  // namespace hotbed::energy
