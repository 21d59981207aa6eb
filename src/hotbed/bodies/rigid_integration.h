#pragma once
// Velocity-Verlet integration of rigid multi-sphere bodies (PHYSICS.md §6).
//
// Translation (M [kg], V [m/s], x_c [m], F [N]):
//     V ← V + ½Δt F/M;  x_c ← x_c + Δt V;  … forces …;  V ← V + ½Δt F/M
// Rotation, with the world-frame angular momentum L [kg m²/s] and torque T [N m] about x_c:
//     L ← L + ½Δt T;  q ← Φ_Δt(q; L);  … forces …;  L ← L + ½Δt T;  ω = R I⁻¹ Rᵀ L
// Φ_Δt is the free-rotor flow split into exact rotations about the body's principal axes,
//     Φ_Δt = R₃(Δt/2) ∘ R₂(Δt/2) ∘ R₁(Δt) ∘ R₂(Δt/2) ∘ R₃(Δt/2),
// R_k(h): q ← q ⊗ (cos(θ/2), sin(θ/2) e_k) with θ = h (Rᵀ L)_k / I_k: the NO_SQUISH splitting
// of Miller et al., J. Chem. Phys. 116 (2002) 8649 (as in LAMMPS fix rigid/nve; also Dullweber,
// Leimkuhler & McLachlan, J. Chem. Phys. 107 (1997) 5840). Each R_k is the exact flow of
// ½(Rᵀ L)_k²/I_k, which leaves the world L unchanged, so L is kept in the world frame and is
// not touched at all when torque-free (|L| constant bit for bit); the scheme is symplectic and
// time-reversible, so the rotational energy error stays bounded, O((ω Δt)²), without drift.
// q is renormalised once per step.
//
// Members follow rigidly: x_k = x_c + R(q) b_k, v_k = V + ω × (x_k − x_c), ω_k = ω.
// Body force and torque: F = Σ f_k, T = Σ [(x_k − x_c) × f_k + τ_k], where f_k already holds
// contact, drag and m_k g and τ_k is the torque about the member's centre.
//
// Bodies are independent, so the loops over bodies run in parallel with per-body results that do
// not depend on the schedule. Free spheres (body −1) are left alone.

#include <cmath>
#include <cstddef>

#include "hotbed/bodies/body_store.h"
#include "hotbed/core/vec3.h"
#include "hotbed/particles/particle_store.h"

namespace hotbed::bodies {

/// Free-rotor orientation update over dt [s] for world angular momentum L [kg m²/s] and body
/// principal moments I [kg m²]: the symmetric splitting R₃ R₂ R₁ R₂ R₃ above. Returns the
/// renormalised orientation; L is unchanged by construction.
inline Quat free_rotation(const Quat& q0, const Vec3& angular_momentum,
                          const Vec3& principal_inertia, double dt) {
  Quat q = q0;
  Vec3 l_body = q0.conjugate() * angular_momentum;
  const auto rotate_about = [&](int k, double h) {
    const double theta = h * l_body[k] / principal_inertia[k];
    Quat step(std::cos(0.5 * theta), 0.0, 0.0, 0.0);
    step.vec()[k] = std::sin(0.5 * theta);
    q = q * step;
    // The body turned by +θ about e_k, so a world-fixed L turns by −θ in body coordinates.
    const int i = (k + 1) % 3;
    const int j = (k + 2) % 3;
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    const double li = l_body[i];
    const double lj = l_body[j];
    l_body[i] = c * li + s * lj;
    l_body[j] = -s * li + c * lj;
  };
  rotate_about(2, 0.5 * dt);
  rotate_about(1, 0.5 * dt);
  rotate_about(0, dt);
  rotate_about(1, 0.5 * dt);
  rotate_about(2, 0.5 * dt);
  return q.normalized();
}

/// Whether bodies rotate. kFrozen is the translation-only model of the earlier agglomeration
/// studies: torques are dropped, L = ω = 0 and the orientation never changes.
enum class BodyRotation { kFree, kFrozen };

/// Stops body b's rotation: L = ω = 0, members' velocities V and spins zero. Returns the
/// rotational kinetic energy removed, ½ L·ω [J].
double freeze_rotation(BodyStore& bodies, particles::ParticleStore& particles, std::size_t b);

/// First half of the step: half kick of V and L, drift of x_c, free rotation of q over dt, then
/// member positions, velocities and angular velocities from the body. Uses the force and
/// torque gathered at the end of the previous step.
void initial_integrate(BodyStore& bodies, particles::ParticleStore& particles, double dt,
                       BodyRotation rotation = BodyRotation::kFree);

/// Sums the members' forces and torques into every body's F and T (about x_c).
void gather_forces(BodyStore& bodies, const particles::ParticleStore& particles);

/// Sums the members' forces and torques into body b's F and T (about x_c).
void gather_forces(BodyStore& bodies, const particles::ParticleStore& particles, std::size_t b);

/// Second half of the step: half kick of V and L with the gathered F and T, ω = R I⁻¹ Rᵀ L,
/// then member velocities and angular velocities.
void final_integrate(BodyStore& bodies, particles::ParticleStore& particles, double dt,
                     BodyRotation rotation = BodyRotation::kFree);

/// Sets body b's members' positions x_k = x_c + R b_k, velocities and angular velocities.
void update_members(const BodyStore& bodies, particles::ParticleStore& particles, std::size_t b);

/// Sets body b's members' velocities v_k = V + ω × R b_k and angular velocities ω_k = ω.
void update_member_velocities(const BodyStore& bodies, particles::ParticleStore& particles,
                              std::size_t b);

/// Kinetic energy of body b, ½ M |V|² + ½ L·ω [J].
double kinetic_energy(const BodyStore& bodies, std::size_t b);

}  // namespace hotbed::bodies
