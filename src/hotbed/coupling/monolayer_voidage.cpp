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
  // Projected area per cell first, then the conversion.
  const std::vector<double> area =
      deposit_per_cell(g, p, [](double r) { return std::numbers::pi * r * r; });
  const double cell_area = g.dx() * g.dz();
  voidage.assign(g.cells(), 1.0);
  for (std::size_t c = 0; c < g.cells(); ++c)
    voidage[c] = monolayer_to_bulk_voidage(1.0 - area[c] / cell_area);
}

}  // namespace hotbed::coupling
