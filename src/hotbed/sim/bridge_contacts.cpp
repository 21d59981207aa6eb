#include "hotbed/sim/bridge_contacts.h"

namespace hotbed::sim {

BridgeContacts::BridgeContacts(const params::CaseParams& p)
    : enabled_(p.bridges.enabled),
      continuous_(p.bridges.judgement == params::BridgeJudgement::kContinuous),
      radius_form_(p.bridges.radius),
      neck_cap_(p.bridges.neck_cap) {
  for (const params::MaterialParams& m : p.materials)
    materials_.push_back(bridges::make_bridge_material(m));
}

}  // namespace hotbed::sim
