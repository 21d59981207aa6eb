#pragma once
// Sphere–wall contact for an axis-aligned plane: the law of sphere_contact.h (PHYSICS.md §2)
// with the wall as sphere j of infinite mass at rest (v_j = ω_j = 0, r_j = 0, m* = m_i),
// written out for the normal n = outward · e_axis. The normal never turns, so the stored
// tangential displacement needs no rotation: its normal component is simply kept at zero.
//
//   f = −(kn δ + η_n v_n) n + f_t,   v_n = v·n,   v_c = v + r ω × n,   v_t = v_c − (v_c·n) n
//   torque on the sphere: (r n) × f_t

#include <cmath>

#include "hotbed/contact/contact_model.h"
#include "hotbed/core/vec3.h"

namespace hotbed::contact {

/// Adds to `force` [N] and `torque` [N m] the contact of a sphere (radius r [m], velocity v,
/// angular velocity w) with the plane whose unit normal from the sphere towards the wall is
/// outward · e_Axis; δ > 0 [m]; eta_n [kg/s]. Works component by component (the normal is a
/// coordinate axis), which also keeps the result out of memory round trips.
template <int Axis>
[[gnu::always_inline]] inline void plane_contact(const ContactModel& m, double outward,
                                                 double overlap, double r, const Vec3& v,
                                                 const Vec3& w, double eta_n, double dt,
                                                 Vec3& shear, Vec3& force, Vec3& torque) {
  constexpr int a1 = (Axis + 1) % 3, a2 = (Axis + 2) % 3;
  const double v_n = outward * v[Axis];
  const double f_spring = m.kn * overlap;
  // (r ω) × n has no component along n: only the two tangential axes move.
  const double vt1 = v[a1] + r * outward * w[a2];
  const double vt2 = v[a2] - r * outward * w[a1];
  double s1 = shear[a1] + vt1 * dt;
  double s2 = shear[a2] + vt2 * dt;
  const double shear2 = s1 * s1 + s2 * s2;
  const double limit = m.wall_friction * f_spring;
  double ft1, ft2;
  if (m.kt * m.kt * shear2 > limit * limit) {
    const double inv = 1.0 / std::sqrt(shear2);
    s1 *= inv;
    s2 *= inv;
    ft1 = -limit * s1;
    ft2 = -limit * s2;
    s1 *= limit / m.kt;
    s2 *= limit / m.kt;
  } else {
    const double eta_t = m.tangential_damping_ratio * eta_n;
    ft1 = -m.kt * s1 - eta_t * vt1;
    ft2 = -m.kt * s2 - eta_t * vt2;
  }
  shear[Axis] = 0.0;
  shear[a1] = s1;
  shear[a2] = s2;
  force[Axis] -= (f_spring + eta_n * v_n) * outward;
  force[a1] += ft1;
  force[a2] += ft2;
  // (r n) × f_t with n = outward e_Axis.
  torque[a1] -= r * outward * ft2;
  torque[a2] += r * outward * ft1;
}

}  // namespace hotbed::contact
