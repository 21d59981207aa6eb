#pragma once
// Mass properties of a multi-sphere agglomerate (PHYSICS.md §6). Members touch without
// overlapping, so the sums are exact:
//
//     m   = Σ m_k                                   [kg]
//     x_c = Σ m_k x_k / m,   d_k = x_k − x_c         [m]
//     I   = Σ [ (2/5) m_k r_k² 1 + m_k (|d_k|² 1 − d_k d_kᵀ) ]   [kg m²], world frame about x_c
//
// I = R diag(I1, I2, I3) Rᵀ with I1 ≤ I2 ≤ I3 (Eigen's SelfAdjointEigenSolver); the columns of
// R are the principal axes, made right-handed (det R = +1), and q is R as a unit quaternion
// (body → world). Member offsets in the body frame: b_k = R(q)ᵀ d_k, so x_k = x_c + R(q) b_k.
// Each sphere is a solid homogeneous ball (2/5 m r²), the same value a free sphere uses.

#include <cstdint>
#include <span>
#include <vector>

#include "hotbed/core/vec3.h"
#include "hotbed/particles/particle_store.h"

namespace hotbed::bodies {

/// Moment of inertia of a solid sphere about its centre is kSphereInertia · m r².
inline constexpr double kSphereInertia = 0.4;

/// Mass, centre, inertia and principal frame of a set of spheres.
struct MassProperties {
  double mass = 0.0;                      ///< m [kg]
  Vec3 center = Vec3::Zero();             ///< x_c [m]
  Mat3 inertia = Mat3::Zero();            ///< I about x_c, world frame [kg m²]
  Vec3 principal_moments = Vec3::Zero();  ///< I1 ≤ I2 ≤ I3 [kg m²]
  Quat orientation = Quat::Identity();    ///< principal frame, body → world
  std::vector<Vec3> offsets;              ///< b_k, body frame [m], one per sphere, in input order
};

/// Inertia tensor about `center` in the world frame [kg m²] (spheres' own inertia included).
Mat3 inertia_tensor(std::span<const Vec3> positions, std::span<const double> masses,
                    std::span<const double> radii, const Vec3& center);

/// Mass properties of spheres given by position [m], mass [kg] and radius [m] (equal lengths,
/// at least one sphere with positive mass).
MassProperties compute_mass_properties(std::span<const Vec3> positions,
                                       std::span<const double> masses,
                                       std::span<const double> radii);

/// Mass properties of the particles `members` of a store, at their current positions.
MassProperties compute_mass_properties(const particles::ParticleStore& particles,
                                       std::span<const std::int32_t> members);

}  // namespace hotbed::bodies
