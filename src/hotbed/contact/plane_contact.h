#pragma once
// Sphere–wall contact for an axis-aligned plane under the paper's linear law, with η_n given:
// contact_law.h's plane_contact with the global ContactModel (see sphere_contact.h).
//
//   f = −(kn δ + η_n v_n) n + f_t,   v_n = v·n,   v_c = v + r ω × n,   v_t = v_c − (v_c·n) n
//   torque on the sphere: (r n) × f_t

#include "hotbed/contact/contact_law.h"
#include "hotbed/contact/contact_model.h"
#include "hotbed/core/vec3.h"

namespace hotbed::contact {

/// Adds to `force` [N] and `torque` [N m] the contact of a sphere (radius r [m], velocity v,
/// angular velocity w) with the plane of normal outward · e_Axis; δ > 0 [m]; eta_n [kg/s].
template <int Axis>
[[gnu::always_inline]] inline void plane_contact(const ContactModel& m, double outward,
                                                 double overlap, double r, const Vec3& v,
                                                 const Vec3& w, double eta_n, double dt,
                                                 Vec3& shear, Vec3& force, Vec3& torque) {
  // The linear damping's per-pair constant is η_n itself.
  plane_contact<PaperLinearLaw, Axis>(linear_coefficients(m, m.wall_friction), outward, overlap, r,
                                      eta_n, v, w, dt, shear, force, torque);
}

}  // namespace hotbed::contact
