#pragma once
// Rigid-body kinematics shared by the body store, the integrator and the merge.
//
// Orientation: unit quaternion q (body → world), R = R(q), stored as (w, x, y, z).
// Principal moments I = (I1, I2, I3) [kg m²] in the body frame; L [kg m²/s] world-frame angular
// momentum about the centre of mass; ω [rad/s] world-frame angular velocity:
//
//     ω = R diag(1/I) Rᵀ L,        E_rot = ½ L·ω = ½ Σ_k (Rᵀ L)_k² / I_k   [J]
//     x_k = x_c + R b_k,           v_k = V + ω × (R b_k)
//
// with b_k [m] a member's offset from the centre in the body frame.

#include <Eigen/Core>

#include "hotbed/core/vec3.h"

namespace hotbed::bodies {

/// A quaternion as stored: (w, x, y, z).
using Vec4 = Eigen::Vector4d;

/// Stored (w, x, y, z) → Eigen quaternion (Eigen's own coeffs() order is x, y, z, w).
inline Quat to_quat(const Vec4& q) { return Quat(q[0], q[1], q[2], q[3]); }

/// Eigen quaternion → stored (w, x, y, z).
inline Vec4 to_vec4(const Quat& q) { return Vec4(q.w(), q.x(), q.y(), q.z()); }

/// World-frame angular velocity ω = R diag(1/I) Rᵀ L [rad/s].
inline Vec3 angular_velocity_from_momentum(const Quat& q, const Vec3& principal_inertia,
                                           const Vec3& angular_momentum) {
  const Vec3 l_body = q.conjugate() * angular_momentum;
  return q * l_body.cwiseQuotient(principal_inertia);
}

/// Rotational kinetic energy ½ Σ_k (Rᵀ L)_k² / I_k [J].
inline double rotational_energy(const Quat& q, const Vec3& principal_inertia,
                                const Vec3& angular_momentum) {
  const Vec3 l_body = q.conjugate() * angular_momentum;
  return 0.5 * l_body.cwiseProduct(l_body).cwiseQuotient(principal_inertia).sum();
}

}  // namespace hotbed::bodies
