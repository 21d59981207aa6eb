#pragma once
// The solid bridges of the sphere–sphere contacts inside the DEM step (PHYSICS.md §5): the
// lifecycle of bridges/bridge_lifecycle.h applied to the per-pair history (neck x², δmax and
// the contact time live in contact::PairHistory beside the tangential displacement).
//
// Per contact and DEM step in contact: δmax = max(δmax, δ_e, the peak of δ_e between the last
// steps) with δ_e the overlap the contact's load alone makes, asked of the normal sub-model
// (δ − f_coh/kn for the linear spring); the time in contact and the neck's growth are counted
// from the instant the contact began to the instant it ended, inside the steps
// (contact/contact_timing.h);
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

#include <algorithm>
#include <cstdint>
#include <vector>

#include "hotbed/bridges/bridge_lifecycle.h"
#include "hotbed/bridges/overlap_peak.h"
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

  /// One step in contact of entry k between spheres i and j with overlap `delta` [m], of which
  /// `time_in_contact` [s] (the step, or the share after the contact began:
  /// contact/contact_timing.h) was spent in contact: grows the bridge and returns its cohesion
  /// f_coh [N] (attractive, along the normal). The normal sub-model `Normal` with the pair's
  /// coefficients `c` and reduced radius r_eff [m] gives δ_e, whose peak between the steps sets
  /// δmax (bridges/overlap_peak.h).
  template <typename Normal>
  double in_contact(contact::PairHistory& h, std::int64_t k, const particles::ParticleStore& p,
                    int i, int j, double delta, double time_in_contact,
                    const contact::PairCoefficients& c, double r_eff) const {
    const int m = hotter_material(p, i, j);
    bridges::BridgeState s{h.neck_squared[k], h.delta_max[k], 0.0, 0.0};
    const double f_coh = bridges::bridge_cohesion(s, materials_[m]);
    const double elastic = Normal::elastic_overlap(c, delta, f_coh, r_eff);
    s.delta_max = std::max(
        s.delta_max, bridges::interpolated_peak(h.overlap_before[k], h.overlap_last[k], elastic));
    h.overlap_before[k] = h.overlap_last[k];
    h.overlap_last[k] = elastic;
    bridges::bridge_in_contact(s, elastic, time_in_contact, hot(p, i, j), bridge_radius(p, i, j),
                               materials_[m], cap_radius(p, i, j), hot_factor(p, i, j));
    h.neck_squared[k] = s.neck_squared;
    h.delta_max[k] = s.delta_max;
    return bridges::bridge_cohesion(s, materials_[m]);
  }

  /// The judgement when entry k's overlap has returned to zero (kNone when it had no bridge),
  /// against f_rep,max = Normal's spring force at δmax, after the neck grew over the share of
  /// the step `time_in_contact` [s] before the overlap reached zero; the judgement's contact time
  /// includes it.
  template <typename Normal>
  bridges::Judgement at_separation(const contact::PairHistory& h, std::int64_t k,
                                   const particles::ParticleStore& p, int i, int j,
                                   const contact::PairCoefficients& c, double r_eff,
                                   double time_in_contact) const {
    if (h.neck_squared[k] <= 0.0) return {};
    const bridges::BridgeMaterial& m = materials_[hotter_material(p, i, j)];
    bridges::BridgeState s{h.neck_squared[k], h.delta_max[k], h.contact_time[k] + time_in_contact,
                           0.0};
    s.neck_squared =
        bridges::grow_neck(s.neck_squared, hot(p, i, j), time_in_contact, bridge_radius(p, i, j), m,
                           cap_radius(p, i, j), hot_factor(p, i, j));
    return bridges::bridge_judged_at_separation(s, Normal::force_at(c, s.delta_max, r_eff), m);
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
  double bridge_radius(const particles::ParticleStore& p, int i, int j) const {
    return bridges::bridge_radius(p.radius[i], p.radius[j], radius_form_);
  }
  double cap_radius(const particles::ParticleStore& p, int i, int j) const {
    return bridges::neck_cap_radius(p.radius[i], p.radius[j], neck_cap_);
  }
  // The hotter sphere (i on a tie, as hotter_material) sets the growth: its cached factor.
  double hot_factor(const particles::ParticleStore& p, int i, int j) const {
    return growth_factor_[p.id[p.temperature[j] > p.temperature[i] ? j : i]];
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
