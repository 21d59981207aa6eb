#pragma once
// Sphere–wall contact for an axis-aligned plane: the law of sphere_contact.h (PHYSICS.md §2)
// with the wall as sphere j of infinite mass at rest (v_j = ω_j = 0, r_j = 0, m* = m_i),
// written out for the normal n = outward · e_axis. The normal never turns, so the stored
// tangential displacement needs no rotation: its normal component is simply kept at zero.
//
//   f = −(kn δ + η_n v_n) n + f_t,   v_n = v·n,   v_c = v + r ω × n,   v_t = v_c − (v_c·n) n
//   torque on the sphere: (r n) × f_t

#include "hotbed/contact/contact_model.h"
#include "hotbed/contact/sphere_contact.h"
#include "hotbed/contact/tangential_history.h"
#include "hotbed/core/vec3.h"

namespace hotbed::contact {

/// Contact of a sphere (radius r [m], velocity v, angular velocity w) with the plane whose
/// unit normal from the sphere towards the wall is outward · e_Axis; δ > 0 [m]; eta_n [kg/s].
template <int Axis>
[[gnu::always_inline]] inline ContactForce plane_contact(const ContactModel& m, double outward,
                                                         double overlap, double r, const Vec3& v,
                                                         const Vec3& w, double eta_n, double dt,
                                                         Vec3& shear) {
  constexpr int a1 = (Axis + 1) % 3, a2 = (Axis + 2) % 3;
  const double v_n = outward * v[Axis];
  const double f_spring = m.kn * overlap;
  // (r ω) × n has no component along n: only the two tangential axes move.
  Vec3 v_t;
  v_t[Axis] = 0.0;
  v_t[a1] = v[a1] + r * outward * w[a2];
  v_t[a2] = v[a2] - r * outward * w[a1];

  shear[Axis] = 0.0;
  shear += v_t * dt;
  const double shear2 = shear.squaredNorm();
  const double limit = m.wall_friction * f_spring;
  Vec3 f_t;
  if (m.kt * m.kt * shear2 > limit * limit) {
    const Vec3 direction = shear / std::sqrt(shear2);
    shear = direction * (limit / m.kt);
    f_t = -limit * direction;
  } else {
    f_t = -m.kt * shear - (m.tangential_damping_ratio * eta_n) * v_t;
  }
  ContactForce c;
  c.force_on_i = f_t;
  c.force_on_i[Axis] = -(f_spring + eta_n * v_n) * outward;
  // (r n) × f_t with n = outward e_Axis.
  c.torque_on_i[Axis] = 0.0;
  c.torque_on_i[a1] = -r * outward * f_t[a2];
  c.torque_on_i[a2] = r * outward * f_t[a1];
  c.torque_on_j = Vec3::Zero();
  return c;
}

}  // namespace hotbed::contact
