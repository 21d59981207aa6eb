#pragma once
// Perfectly inelastic merging of rigid bodies and free spheres into one multi-sphere body
// (PHYSICS.md §6, §9 item 5). For parts p (a body, or a free sphere with I_p = (2/5) m r²):
//
//     m   = Σ m_p                       x_c = Σ m_p x_p / m         V = Σ m_p V_p / m
//     L   = Σ [ L_p + m_p (x_p − x_c) × (V_p − V) ],   L_p = I_p ω_p (world frame, about x_p)
//     ω   = I_new⁻¹ L                   (I_new, principal frame and offsets b_k from the members'
//                                        current positions, see mass_properties.h)
//     ΔE  = Σ [ ½ m_p |V_p − V|² + ½ L_p·ω_p ] − ½ L·ω   ≥ 0                      [J]
//
// Linear momentum m V and angular momentum about the origin, L + m x_c × V, are conserved;
// ΔE ≥ 0 because the rigid motion has the least kinetic energy for the given momenta. The
// energy is computed in the centre-of-mass frame, which avoids cancelling ½ m |V|².
// Members keep their positions and get the rigid velocities v_k = V + ω × (x_k − x_c), ω_k = ω.
// The merged body's F and T are gathered from the members' current particle forces, so the
// next half kick of the velocity-Verlet step sees the same forces the parts had.

#include <vector>

#include "hotbed/bodies/body_store.h"
#include "hotbed/core/error.h"
#include "hotbed/particles/particle_store.h"

namespace hotbed::bodies {

/// Outcome of a merge.
struct MergeResult {
  int body = -1;               ///< index of the body now holding the parts (−1: a lone sphere)
  bool merged = false;         ///< false when everything already was one body (no change)
  double energy_lost = 0.0;    ///< kinetic energy lost ΔE [J], translational + rotational, ≥ 0
  double energy_before = 0.0;  ///< kinetic energy of the parts in their centre-of-mass frame [J]
};

/// ΔE may come out below zero by round-off; more negative than this fraction of energy_before
/// is reported as an error (a bug, not physics). Smaller negative values are reported as 0.
inline constexpr double kMergeEnergyTolerance = 1e-10;

/// Merges the body (or free sphere) holding particle_a with the one holding particle_b into one
/// new body, appended at the end; the old bodies are removed (later indices shift down). A
/// no-op if both already belong to one body. Errors (nothing changed): an index out of range,
/// or an energy gain beyond round-off.
Result<MergeResult> merge(BodyStore& bodies, particles::ParticleStore& particles, int particle_a,
                          int particle_b);

/// Merges every body or free sphere holding one of `particle_ids` into one body, as merge()
/// does for two (used by the case's glue groups at the start). Errors (nothing changed): an
/// empty list, an index out of range, or an energy gain beyond round-off.
Result<MergeResult> glue(BodyStore& bodies, particles::ParticleStore& particles,
                         const std::vector<int>& particle_ids);

}  // namespace hotbed::bodies
