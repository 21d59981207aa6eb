#pragma once
// The solid bridges of the sphere–sphere contacts inside the DEM step (PHYSICS.md §5): the
// lifecycle of bridges/bridge_lifecycle.h applied to the per-pair history (neck x², δmax and
// the contact time live in contact::PairHistory beside the tangential displacement).
//
// Per contact and DEM step in contact: δmax = max(δmax, δ_e) with δ_e the overlap the
// contact's load alone makes, asked of the normal sub-model (δ − f_coh/kn for the linear spring);
// above T_soft the neck grows with the temperature of the hotter sphere, x² += 3 γ r Δt/(2 μ_p(T)),
// capped at x = cap · r_min; the bridge pulls the spheres together with f_coh = π x² σ along the
// normal. When the overlap returns to zero the contact is judged: f_coh > f_rep,max (the spring
// force at δmax, kn δmax for the linear spring) sinters the two spheres' bodies into one
// agglomerate, otherwise the bridge breaks. `judge: continuous` also sinters during contact while
// the pair unloads (δ_e < δmax). A pair of two materials takes the hotter sphere's (it sets μ_p).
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
#include "hotbed/contact/pair_coefficients.h"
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

  /// Brings the growth factor exp(−Es/(R T)) of every sphere up to its current temperature
  /// (bridges/viscous_flow_bridge.h growth_factor), evaluating it only for the spheres whose
  /// temperature changed: before the pair loop of each step with bridges. Kept by sphere id,
  /// which the engine's reordering and elutriation leave unchanged.
  void refresh_growth_factors(const particles::ParticleStore& p, int threads);

  /// One step in contact of entry k between spheres i and j with overlap `delta` [m]: grows
  /// the bridge and returns its cohesion f_coh [N] (attractive, along the normal). The normal
  /// sub-model `Normal` with the pair's coefficients `c` and reduced radius r_eff [m] gives δ_e.
  template <typename Normal>
  double in_contact(contact::PairHistory& h, std::int64_t k, const particles::ParticleStore& p,
                    int i, int j, double delta, double dt, const contact::PairCoefficients& c,
                    double r_eff) const {
    const int m = hotter_material(p, i, j);
    // The hotter sphere (i on a tie, as hotter_material) sets the growth: its cached factor.
    const int hot_sphere = p.temperature[j] > p.temperature[i] ? j : i;
    bridges::BridgeState s{h.neck_squared[k], h.delta_max[k], 0.0, 0.0};
    const double r = bridges::bridge_radius(p.radius[i], p.radius[j], radius_form_);
    const double cap = bridges::neck_cap_radius(p.radius[i], p.radius[j], neck_cap_);
    const double f_coh = bridges::bridge_cohesion(s, materials_[m]);
    bridges::bridge_in_contact(s, Normal::elastic_overlap(c, delta, f_coh, r_eff), dt, hot(p, i, j),
                               r, materials_[m], cap, growth_factor_[p.id[hot_sphere]]);
    h.neck_squared[k] = s.neck_squared;
    h.delta_max[k] = s.delta_max;
    return bridges::bridge_cohesion(s, materials_[m]);
  }

  /// The judgement when entry k's overlap has returned to zero (kNone when it had no bridge),
  /// against f_rep,max = Normal's spring force at δmax.
  template <typename Normal>
  bridges::Judgement at_separation(const contact::PairHistory& h, std::int64_t k,
                                   const particles::ParticleStore& p, int i, int j,
                                   const contact::PairCoefficients& c, double r_eff) const {
    if (h.neck_squared[k] <= 0.0) return {};
    bridges::BridgeState s{h.neck_squared[k], h.delta_max[k], h.contact_time[k], 0.0};
    return bridges::bridge_judged_at_separation(s, Normal::force_at(c, s.delta_max, r_eff),
                                                materials_[hotter_material(p, i, j)]);
  }

  /// `judge: continuous`: whether entry k, in contact with overlap `delta`, sinters now.
  template <typename Normal>
  bridges::Judgement during_contact(const contact::PairHistory& h, std::int64_t k,
                                    const particles::ParticleStore& p, int i, int j, double delta,
                                    const contact::PairCoefficients& c, double r_eff) const {
    const int m = hotter_material(p, i, j);
    bridges::BridgeState s{h.neck_squared[k], h.delta_max[k], h.contact_time[k], 0.0};
    const double f_coh = bridges::bridge_cohesion(s, materials_[m]);
    return bridges::bridge_continuous_judgement(s, Normal::elastic_overlap(c, delta, f_coh, r_eff),
                                                Normal::force_at(c, s.delta_max, r_eff),
                                                materials_[m]);
  }

  /// π x² σ of entry k with the material of the hotter of spheres i and j [N].
  double cohesion(const contact::PairHistory& h, std::int64_t k, const particles::ParticleStore& p,
                  int i, int j) const {
    return bridges::cohesion_force(h.neck_squared[k],
                                   materials_[hotter_material(p, i, j)].tensile_strength);
  }

 private:
  static double hot(const particles::ParticleStore& p, int i, int j) {
    return p.temperature[i] > p.temperature[j] ? p.temperature[i] : p.temperature[j];
  }
  static int hotter_material(const particles::ParticleStore& p, int i, int j) {
    return p.temperature[j] > p.temperature[i] ? p.material[j] : p.material[i];
  }

  bool enabled_;
  bool continuous_;
  params::BridgeRadius radius_form_;
  double neck_cap_;
  std::vector<bridges::BridgeMaterial> materials_;
  std::vector<double> growth_factor_;       ///< by sphere id
  std::vector<double> factor_temperature_;  ///< the temperature each factor is for [K]
};

}  // namespace hotbed::sim
