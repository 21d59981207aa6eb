#include "hotbed/gas/gas_pressure_drop.h"

namespace hotbed::gas {

double inlet_pressure(const GasField& field) {
  const GasGrid& g = field.grid;
  // Layer k = 0 is the first nx ny cells, layer 1 the next.
  const std::size_t layer = g.layer_cells();
  double sum = 0.0;
  for (std::size_t c = 0; c < layer; ++c) {
    const double p0 = field.pressure[c];
    sum += g.nz > 1 ? p0 + 0.5 * (p0 - field.pressure[c + layer]) : p0;
  }
  return sum / static_cast<double>(layer);
}

double pressure_drop(const GasField& field, const GasProperties& gas, double gravity_z,
                     double outlet_pressure) {
  return inlet_pressure(field) - outlet_pressure + gas.density * gravity_z * field.grid.height;
}

}  // namespace hotbed::gas
