#pragma once
// The paper's linear law (PHYSICS.md §2) for one sphere–sphere or sphere–wall contact, called
// with the global ContactModel: the composed kernel of contact_law.h with the linear spring,
// linear damping and linear history, for callers (tests, tools) that hold no coefficient table.
//
// Inputs for the pair (i, j): unit normal n from i to j, overlap δ > 0 [m], radii [m],
// velocities [m/s], angular velocities [rad/s], reduced mass m* [kg]. The relative velocity of
// the contact point is v_c = v_i − v_j + (r_i ω_i + r_j ω_j) × n. Outputs: the force on i
// (j gets its negative) and the torques about each centre, (r_i n) × f_t on i and
// (r_j n) × f_t on j — the lever arm reaches the contact point.
// A wall is sphere j with v_j = ω_j = 0, r_j = 0 and m* = m_i.

#include "hotbed/contact/contact_law.h"
#include "hotbed/contact/contact_model.h"
#include "hotbed/core/vec3.h"

namespace hotbed::contact {

[[gnu::always_inline]] inline ContactForce sphere_contact(const ContactModel& m, double friction,
                                                          const Vec3& n, double overlap, double r_i,
                                                          double r_j, const Vec3& v_i,
                                                          const Vec3& v_j, const Vec3& w_i,
                                                          const Vec3& w_j, double m_eff, double dt,
                                                          Vec3& shear) {
  // The linear law ignores R*; a wall (r_j = 0) has none.
  const PairCoefficients c = linear_coefficients(m, friction);
  return pair_contact<PaperLinearLaw>(c, n, overlap, r_i, r_j, v_i, v_j, w_i, w_j,
                                      LinearDamping::pair_constant(c, m_eff), 0.0, dt, shear);
}

}  // namespace hotbed::contact
