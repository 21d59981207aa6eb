#include "hotbed/gas/gas_pressure_drop.h"

namespace hotbed::gas {

double inlet_pressure(const GasField& field) {
  const GasGrid& g = field.grid;
  double sum = 0.0;
  for (int i = 0; i < g.nx; ++i) {
    const double p0 = field.pressure[g.cell(i, 0)];
    sum += g.nz > 1 ? p0 + 0.5 * (p0 - field.pressure[g.cell(i, 1)]) : p0;
  }
  return sum / g.nx;
}

double pressure_drop(const GasField& field, const GasProperties& gas, double gravity_z,
                     double outlet_pressure) {
  return inlet_pressure(field) - outlet_pressure + gas.density * gravity_z * field.grid.height;
}

}  // namespace hotbed::gas
