#pragma once
// The solid bridges of the sphere–sphere contacts inside the DEM step (PHYSICS.md §5): the
// lifecycle of bridges/bridge_lifecycle.h applied to the per-pair history (neck x², δmax and
// the contact time live in contact::PairHistory beside the tangential displacement).
//
// Per contact and DEM step in contact: δmax = max(δmax, δ_e) with δ_e = δ − f_coh/kn, the
// overlap the contact's load makes (see below); above T_soft the neck grows with the
// temperature of the hotter sphere, x² += 3 γ r Δt/(2 μ_p(T)), capped at x = cap · r_min; the
// bridge pulls the spheres together with f_coh = π x² σ along the normal. When the overlap
// returns to zero the contact is judged: f_coh > f_rep,max = kn δmax sinters the two spheres'
// bodies into one agglomerate, otherwise the bridge breaks. `judge: continuous` also sinters
// during contact while the pair unloads (δ_e < δmax). A pair of two materials takes the hotter
// sphere's (it sets μ_p).
//
// Why δ_e and not δ: the bridge's pull adds f_coh/kn to the overlap of a resting contact, so
// with δmax = max δ the inequality kn δmax ≥ f_coh would hold at every instant of a
// quasi-static contact and no gently loaded contact could ever sinter — the opposite of what
// PHYSICS.md §5 concludes. kn δmax with δ_e is the largest repulsive load the contact carried
// (docs/model.md).
// Sphere–wall contacts carry no bridge.

#include <cstdint>
#include <vector>

#include "hotbed/bridges/bridge_lifecycle.h"
#include "hotbed/contact/pair_history.h"
#include "hotbed/params/case_params.h"
#include "hotbed/particles/particle_store.h"

namespace hotbed::sim {

/// Two spheres whose bodies are to be merged after the step.
struct SinterEvent {
  int i = 0, j = 0;
};

class BridgeContacts {
 public:
  explicit BridgeContacts(const params::CaseParams& p);

  bool enabled() const { return enabled_; }
  bool continuous() const { return continuous_; }

  /// One step in contact of entry k between spheres i and j with overlap `delta` [m]: grows
  /// the bridge and returns its cohesion f_coh [N] (attractive, along the normal).
  double in_contact(contact::PairHistory& h, std::int64_t k, const particles::ParticleStore& p,
                    int i, int j, double delta, double dt) const {
    const int m = hotter_material(p, i, j);
    bridges::BridgeState s{h.neck_squared[k], h.delta_max[k], 0.0, 0.0};
    const double r = bridges::bridge_radius(p.radius[i], p.radius[j], radius_form_);
    const double cap = bridges::neck_cap_radius(p.radius[i], p.radius[j], neck_cap_);
    bridges::bridge_in_contact(s, elastic_overlap(s, m, delta), dt, hot(p, i, j), r, materials_[m],
                               cap);
    h.neck_squared[k] = s.neck_squared;
    h.delta_max[k] = s.delta_max;
    return bridges::bridge_cohesion(s, materials_[m]);
  }

  /// The judgement when entry k's overlap has returned to zero (kNone when it had no bridge).
  bridges::Judgement at_separation(const contact::PairHistory& h, std::int64_t k,
                                   const particles::ParticleStore& p, int i, int j) const {
    if (h.neck_squared[k] <= 0.0) return {};
    bridges::BridgeState s{h.neck_squared[k], h.delta_max[k], h.contact_time[k], 0.0};
    return bridges::bridge_at_separation(s, kn_, materials_[hotter_material(p, i, j)]);
  }

  /// `judge: continuous`: whether entry k, in contact with overlap `delta`, sinters now.
  bridges::Judgement during_contact(const contact::PairHistory& h, std::int64_t k,
                                    const particles::ParticleStore& p, int i, int j,
                                    double delta) const {
    const int m = hotter_material(p, i, j);
    bridges::BridgeState s{h.neck_squared[k], h.delta_max[k], h.contact_time[k], 0.0};
    return bridges::bridge_continuous_check(s, elastic_overlap(s, m, delta), kn_, materials_[m]);
  }

  /// π x² σ of entry k with the material of the hotter of spheres i and j [N].
  double cohesion(const contact::PairHistory& h, std::int64_t k, const particles::ParticleStore& p,
                  int i, int j) const {
    return bridges::cohesion_force(h.neck_squared[k],
                                   materials_[hotter_material(p, i, j)].tensile_strength);
  }

 private:
  /// The overlap the contact's load makes, δ − f_coh/kn: the bridge's own pull excluded.
  double elastic_overlap(const bridges::BridgeState& s, int material, double delta) const {
    const double pulled_in = bridges::bridge_cohesion(s, materials_[material]) / kn_;
    return delta > pulled_in ? delta - pulled_in : 0.0;
  }
  static double hot(const particles::ParticleStore& p, int i, int j) {
    return p.temperature[i] > p.temperature[j] ? p.temperature[i] : p.temperature[j];
  }
  static int hotter_material(const particles::ParticleStore& p, int i, int j) {
    return p.temperature[j] > p.temperature[i] ? p.material[j] : p.material[i];
  }

  bool enabled_;
  bool continuous_;
  double kn_;
  params::BridgeRadius radius_form_;
  double neck_cap_;
  std::vector<bridges::BridgeMaterial> materials_;
};

}  // namespace hotbed::sim
