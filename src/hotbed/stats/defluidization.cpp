#include "hotbed/stats/defluidization.h"

#include <algorithm>

#include "hotbed/stats/pressure_spread.h"

namespace hotbed::stats {

Defluidization defluidization(const particles::ParticleStore& p, const gas::GasGrid& grid,
                              const BedStats& bed, std::optional<double> pressure_spread) {
  Defluidization d;
  const double ratio = bed.pressure_drop_ratio;
  d.support_loss =
      ratio < 1.0
          ? std::clamp(1.0 - ratio, 0.0, 1.0)
          : std::clamp((ratio - kOverloadStart) / (kOverloadFull - kOverloadStart), 0.0, 1.0);
  d.no_bubbles = std::clamp(1.0 - bed.bubble_fraction / kBubblingFraction, 0.0, 1.0);
  if (pressure_spread) {
    d.still_pressure = still_pressure(*pressure_spread);
    d.no_bubbles = std::max(d.no_bubbles, d.still_pressure);
  }
  const double layer = 2.0 * grid.dz();
  double mass = 0.0, immobile = 0.0, agglomerated = 0.0, heat = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.position[i].z() >= layer) continue;
    mass += p.mass[i];
    if (p.velocity[i].norm() < kImmobileSpeed) immobile += p.mass[i];
    if (p.body[i] >= 0) agglomerated += p.mass[i];
    heat += p.mass[i] * p.temperature[i];
  }
  if (mass > 0.0) {
    d.immobile_bottom = immobile / mass;
    d.agglomerated_bottom = agglomerated / mass;
    d.bottom_temperature = heat / mass;
  }
  d.index = 0.25 * (d.support_loss + d.no_bubbles + d.immobile_bottom + d.agglomerated_bottom);
  return d;
}

}  // namespace hotbed::stats
