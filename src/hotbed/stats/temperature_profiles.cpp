#include "hotbed/stats/temperature_profiles.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hotbed/stats/bed_stats.h"

namespace hotbed::stats {

std::vector<double> gas_temperature_profile(const gas::GasField& gas) {
  return layer_means(gas.grid, gas.temperature);
}

std::vector<double> particle_temperature_profile(const gas::GasGrid& grid,
                                                 const particles::ParticleStore& p) {
  std::vector<double> sum(grid.nz, 0.0);
  std::vector<int> count(grid.nz, 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int k =
        std::clamp(static_cast<int>(std::floor(p.position[i].z() / grid.dz())), 0, grid.nz - 1);
    sum[k] += p.temperature[i];
    ++count[k];
  }
  std::vector<double> profile(grid.nz, std::numeric_limits<double>::quiet_NaN());
  for (int k = 0; k < grid.nz; ++k)
    if (count[k] > 0) profile[k] = sum[k] / count[k];
  return profile;
}

double gas_outlet_temperature(const gas::GasField& gas) {
  const gas::GasGrid& g = gas.grid;
  double flow = 0.0, carried = 0.0, plain = 0.0;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double t = gas.temperature[g.cell(i, j, g.nz - 1)];
      const double w = std::max(0.0, gas.w[g.z_face(i, j, g.nz)]);
      flow += w;
      carried += w * t;
      plain += t;
    }
  return flow > 0.0 ? carried / flow : plain / static_cast<double>(g.layer_cells());
}

}  // namespace hotbed::stats
