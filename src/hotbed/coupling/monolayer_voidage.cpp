#include "hotbed/coupling/monolayer_voidage.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hotbed/coupling/voidage_deposition.h"

namespace hotbed::coupling {

double monolayer_to_bulk_voidage(double area_voidage) {
  static const double kDensest = 2.0 / std::sqrt(std::numbers::pi * std::sqrt(3.0));
  const double solid = 1.0 - std::clamp(area_voidage, 0.0, 1.0);
  return 1.0 - kDensest * solid * std::sqrt(solid);
}

void deposit_monolayer_voidage(const gas::GasGrid& g, const particles::ParticleStore& p,
                               std::vector<double>& voidage) {
  // Projected area per cell first, in store order (independent of threads), then the
  // conversion.
  std::vector<double> area(g.cells(), 0.0);
  for (std::size_t n = 0; n < p.size(); ++n) {
    if (above_gas(g, p.position[n].z())) continue;
    const double ap = std::numbers::pi * p.radius[n] * p.radius[n];
    const CellWeights c = deposit_weights(g, p.position[n].x(), p.position[n].z());
    for (int j = 0; j < 4; ++j) area[static_cast<std::size_t>(c.cell[j])] += c.weight[j] * ap;
  }
  const double cell_area = g.dx() * g.dz();
  voidage.assign(g.cells(), 1.0);
  for (std::size_t c = 0; c < g.cells(); ++c)
    voidage[c] = monolayer_to_bulk_voidage(1.0 - area[c] / cell_area);
}

}  // namespace hotbed::coupling
