#include "hotbed/sim/bridge_contacts.h"

#include <limits>

namespace hotbed::sim {

BridgeContacts::BridgeContacts(const params::CaseParams& p)
    : enabled_(p.bridges.enabled),
      continuous_(p.bridges.judgement == params::BridgeJudgement::kContinuous),
      radius_form_(p.bridges.radius),
      neck_cap_(p.bridges.neck_cap) {
  for (const params::MaterialParams& m : p.materials)
    materials_.push_back(bridges::make_bridge_material(m));
}

void BridgeContacts::refresh_growth_factors(const particles::ParticleStore& p, int threads) {
  const std::size_t ids = p.id_bound();
  if (growth_factor_.size() < ids) {
    growth_factor_.resize(ids, 0.0);
    factor_temperature_.resize(ids, std::numeric_limits<double>::quiet_NaN());  // none yet
  }
  const int n = static_cast<int>(p.size());
  // Each sphere writes its own id's entries.
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int i = 0; i < n; ++i) {
    const auto id = static_cast<std::size_t>(p.id[i]);
    const double t = p.temperature[i];
    if (t == factor_temperature_[id]) continue;
    factor_temperature_[id] = t;
    // At or below the softening point no neck grows (grow_neck): no factor needed.
    const bridges::BridgeMaterial& m = materials_[p.material[i]];
    growth_factor_[id] = t > m.softening_temperature ? bridges::growth_factor(t, m) : 0.0;
  }
}

}  // namespace hotbed::sim
