#pragma once
// Life of one solid bridge, per contact pair (PHYSICS.md §5 items 1–4; paper Eqs. 3–7;
// Frenkel's viscous sintering). A pure state machine over a plain struct, called by the DEM
// loop per contact per step; the kernels are in viscous_flow_bridge.h.
//
//   first contact:     x² = 0, t_con = 0, δmax = 0                   (BridgeState{})
//   each step touching (δ > 0):  t_con += Δt;  δmax = max(δmax, δ);
//                      x² += 3 γ r Δt/(2 μ_p(T_hot)) if T_hot > T_soft, x ≤ x_cap
//                      the bridge pulls with f_coh = π x² σ along the normal
//   overlap back to 0: f_coh > kn δmax → kSinter (the bodies merge; the state is left as
//                      judged), else kBroken and x² = t_con = δmax = 0
//   judge continuous:  also, while touching and unloading (δ < δmax):
//                      f_coh > kn δmax → kSinter
//   at constant T:     f_coh = kn δmax after t = 2 μ_p kn δmax / (3 γ r π σ)   (from Eq. 3)
//
// Units: δ, δmax [m]; Δt, t_con [s]; T_hot = max(T_i, T_j) [K]; r bridge radius [m] (see
// bridge_radius()); kn [N/m]; forces [N]; x² [m²].
//
// Validity: as viscous_flow_bridge.h (early-stage Newtonian sintering, sphere–sphere pairs).
// Agglomerates are permanent (PHYSICS.md §5 item 5): nothing here breaks a sintered pair.
// Storage: the four doubles of BridgeState are meant as four SoA fields of the per-pair
// history beside the neighbour list, carried across rebuilds while the pair touches.

#include <algorithm>
#include <limits>

#include "hotbed/bridges/viscous_flow_bridge.h"

namespace hotbed::bridges {

/// Bridge state of one contact pair; value-initialised at first contact.
struct BridgeState {
  double neck_squared = 0.0;  ///< x² [m²], neck radius squared
  double delta_max = 0.0;     ///< δmax [m], largest overlap of this contact
  double contact_time = 0.0;  ///< t_con [s], time in contact
  double f_rep_max = 0.0;     ///< kn δmax at the last judgement [N]; 0 before the first
};

/// What a judgement decided.
enum class BridgeOutcome {
  kNone,    ///< nothing yet (continuous check, no sinter)
  kSinter,  ///< f_coh > f_rep,max: the two bodies merge
  kBroken,  ///< the contact opened with f_coh ≤ f_rep,max: the bridge broke, state reset
};

/// A judgement with the numbers it was made on, for the statistics (PHYSICS.md §7, Figs. 5–6).
struct Judgement {
  BridgeOutcome outcome = BridgeOutcome::kNone;
  double f_coh = 0.0;         ///< π x² σ [N] at the judgement
  double f_rep_max = 0.0;     ///< kn δmax [N] at the judgement
  double contact_time = 0.0;  ///< t_con [s] at the judgement
};

/// The bridge's pull f_coh = π x² σ [N] (attractive, along the normal) for the contact force.
inline double bridge_cohesion(const BridgeState& s, const BridgeMaterial& m) {
  return cohesion_force(s.neck_squared, m.tensile_strength);
}

/// One DEM step in contact with overlap delta [m] > 0: t_con += dt, δmax = max(δmax, δ), and
/// the neck grows when t_hot = max(T_i, T_j) [K] > T_soft (bridge radius r [m], neck capped
/// at cap_x [m], e.g. neck_cap_radius()).
/// `factor` = growth_factor(t_hot, m).
inline void bridge_in_contact(BridgeState& s, double delta, double dt, double t_hot, double r,
                              const BridgeMaterial& m, double cap_x, double factor) {
  s.contact_time += dt;
  s.delta_max = std::max(s.delta_max, delta);
  s.neck_squared = grow_neck(s.neck_squared, t_hot, dt, r, m, cap_x, factor);
}

/// As above, the factor evaluated here.
inline void bridge_in_contact(BridgeState& s, double delta, double dt, double t_hot, double r,
                              const BridgeMaterial& m, double cap_x) {
  bridge_in_contact(s, delta, dt, t_hot, r, m, cap_x, growth_factor(t_hot, m));
}

/// Judgement when the overlap has returned to zero against the contact law's largest repulsion
/// f_rep_max [N] (kn δmax for the linear spring): as bridge_at_separation().
inline Judgement bridge_judged_at_separation(BridgeState& s, double f_rep_max,
                                             const BridgeMaterial& m) {
  Judgement j{BridgeOutcome::kBroken, bridge_cohesion(s, m), f_rep_max, s.contact_time};
  if (sinters(j.f_coh, j.f_rep_max)) {
    j.outcome = BridgeOutcome::kSinter;
    s.f_rep_max = j.f_rep_max;
  } else {
    s = BridgeState{};
  }
  return j;
}

/// Judgement when the overlap has returned to zero (kn [N/m]): kSinter if π x² σ > kn δmax
/// (state kept, f_rep_max recorded), else kBroken and the state is reset to BridgeState{}.
/// Never returns kNone.
inline Judgement bridge_at_separation(BridgeState& s, double kn, const BridgeMaterial& m) {
  return bridge_judged_at_separation(s, repulsion_limit(kn, s.delta_max), m);
}

/// As bridge_continuous_check() against the contact law's largest repulsion f_rep_max [N].
inline Judgement bridge_continuous_judgement(BridgeState& s, double delta, double f_rep_max,
                                             const BridgeMaterial& m) {
  s.f_rep_max = f_rep_max;
  Judgement j{BridgeOutcome::kNone, bridge_cohesion(s, m), s.f_rep_max, s.contact_time};
  if (delta < s.delta_max && sinters(j.f_coh, j.f_rep_max)) j.outcome = BridgeOutcome::kSinter;
  return j;
}

/// Judgement during contact for `judge: continuous`; call after bridge_in_contact() of the same
/// step with its overlap delta [m]. kSinter when the pair is unloading (δ < δmax) and
/// π x² σ > kn δmax, else kNone; records f_rep_max = kn δmax and changes nothing else.
inline Judgement bridge_continuous_check(BridgeState& s, double delta, double kn,
                                         const BridgeMaterial& m) {
  return bridge_continuous_judgement(s, delta, repulsion_limit(kn, s.delta_max), m);
}

/// Contact time [s] at constant temperature [K] after which f_coh = kn δmax:
/// t = 2 μ_p kn δmax/(3 γ r π σ) (kn [N/m], delta_max [m], r bridge radius [m]). Infinite at
/// or below T_soft. Ignores the neck cap (the cap can make the threshold unreachable: check
/// π x_cap² σ > kn δmax).
inline double contact_time_to_sinter(double kn, double delta_max, double temperature, double r,
                                     const BridgeMaterial& m) {
  const double rate = neck_growth_rate(temperature, r, m);
  if (rate <= 0.0) return std::numeric_limits<double>::infinity();
  return repulsion_limit(kn, delta_max) / (kPi * m.tensile_strength * rate);
}

}  // namespace hotbed::bridges
