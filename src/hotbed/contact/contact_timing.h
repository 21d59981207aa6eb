#pragma once
// When a contact starts and ends inside the DEM step (PHYSICS.md §5, docs/model.md "contact
// times in physical time"). The loop sees a pair at the steps' instants only, so a contact
// counted by whole steps is up to one step long or short, at random with the phase of its
// start — ±Δt/2 on a 4e-5 s collision at Δt = 4e-6 s, which the neck (x² ∝ t_con) carries.
// Instead, the step's overlap and its rate place the start and the end inside the step:
//
//   overlap rate      δ̇ = −(v_j − v_i)·n            n unit from i to j; the spheres' velocities
//                                                  in the pair loop are the drift velocities
//                                                  of the step just made, so δ̇ Δt is the
//                                                  change of δ over it [m/s]
//   first step seen   δ > 0:  φ_on  = clamp(δ/(δ̇ Δt), 0, 1)          the share of the step
//                                                                      in contact
//   step it opened    δ ≤ 0:  φ_off = clamp(1 + δ/(−δ̇ Δt), 0, 1)      the share before δ = 0
//
// A contact then counts φ_on Δt + (n − 1) Δt + φ_off Δt: its duration to second order in Δt
// for a smooth δ(t). A pair whose overlap rate has the wrong sign for its event (an onset while
// separating: it was already touching within a rebuild or a merge) counts the whole step.
// Units: δ [m] (> 0 overlapping), velocities [m/s], Δt [s]; the fractions are in [0, 1].

#include <algorithm>

#include "hotbed/core/vec3.h"

namespace hotbed::contact {

/// Overlap rate dδ/dt = −(v_j − v_i)·n [m/s] of two spheres, n the unit normal from i to j.
inline double overlap_rate(const Vec3& normal, const Vec3& v_i, const Vec3& v_j) {
  return -(v_j - v_i).dot(normal);
}

/// Share of the step [0, 1] a contact first seen at overlap δ > 0 [m] has been in contact, with
/// overlap rate δ̇ [m/s] over the step dt [s]: δ/(δ̇ Δt), 1 when it was not closing.
inline double onset_fraction(double overlap, double rate, double dt) {
  if (!(rate * dt > overlap)) return 1.0;
  return std::clamp(overlap / (rate * dt), 0.0, 1.0);
}

/// Share of the step [0, 1] a contact that has just opened (overlap δ ≤ 0 now [m]) was still in
/// contact, with overlap rate δ̇ [m/s] over the step dt [s]: 1 + δ/(−δ̇ Δt), 1 when it was not
/// opening.
inline double end_fraction(double overlap, double rate, double dt) {
  if (!(rate < 0.0)) return 1.0;
  return std::clamp(1.0 + overlap / (-rate * dt), 0.0, 1.0);
}

}  // namespace hotbed::contact
