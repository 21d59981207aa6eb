#include "hotbed/stats/bed_stats.h"

namespace hotbed::stats {

double bed_weight_per_area(const particles::ParticleStore& p, double gravity_magnitude,
                           double width, double thickness) {
  double mass = 0.0;
  for (double m : p.mass) mass += m;
  return mass * gravity_magnitude / (width * thickness);
}

double bed_height(const particles::ParticleStore& p) {
  double volume = 0.0, moment = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v = p.radius[i] * p.radius[i] * p.radius[i];  // ∝ volume; 4π/3 cancels
    volume += v;
    moment += v * p.position[i].z();
  }
  return volume > 0.0 ? 2.0 * moment / volume : 0.0;
}

double bubble_fraction(const gas::GasField& gas, double height) {
  const gas::GasGrid& g = gas.grid;
  int cells = 0, bubbles = 0;
  for (int k = 0; k < g.nz && g.cell_z(k) < height; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        ++cells;
        if (gas.voidage[g.cell(i, j, k)] > kBubbleVoidage) ++bubbles;
      }
  return cells > 0 ? static_cast<double>(bubbles) / cells : 0.0;
}

std::vector<double> layer_means(const gas::GasGrid& g, const std::vector<double>& cell_values) {
  std::vector<double> profile(g.nz, 0.0);
  for (int k = 0; k < g.nz; ++k) {
    double sum = 0.0;
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) sum += cell_values[g.cell(i, j, k)];
    profile[k] = sum / static_cast<double>(g.layer_cells());
  }
  return profile;
}

std::vector<double> voidage_profile(const gas::GasField& gas) {
  return layer_means(gas.grid, gas.voidage);
}

BedStats compute_bed_stats(const particles::ParticleStore& p, const gas::GasField& gas,
                           double pressure_drop, double gravity_magnitude) {
  BedStats s;
  s.pressure_drop = pressure_drop;
  const double weight =
      bed_weight_per_area(p, gravity_magnitude, gas.grid.width, gas.grid.thickness);
  s.pressure_drop_ratio = weight > 0.0 ? pressure_drop / weight : 0.0;
  s.bed_height = bed_height(p);
  s.bubble_fraction = bubble_fraction(gas, s.bed_height);
  s.voidage_profile = voidage_profile(gas);
  return s;
}

}  // namespace hotbed::stats
