#pragma once
// One sphere–sphere or sphere–wall contact: normal spring-dashpot plus tangential history
// (PHYSICS.md §2), assembled from normal_spring_dashpot.h and tangential_history.h.
//
// Inputs for the pair (i, j): unit normal n from i to j, overlap δ > 0 [m], radii [m],
// velocities [m/s], angular velocities [rad/s], reduced mass m* [kg]. The relative velocity of
// the contact point is v_c = v_i − v_j + (r_i ω_i + r_j ω_j) × n. Outputs: the force on i
// (j gets its negative) and the torques about each centre, (r_i n) × f_t on i and
// (r_j n) × f_t on j — the lever arm reaches the contact point.
// A wall is sphere j with v_j = ω_j = 0, r_j = 0 and m* = m_i.

#include <cmath>

#include "hotbed/contact/contact_model.h"
#include "hotbed/contact/tangential_history.h"
#include "hotbed/core/vec3.h"

namespace hotbed::contact {

struct ContactForce {
  Vec3 force_on_i;   ///< [N]
  Vec3 torque_on_i;  ///< [N m] about the centre of i
  Vec3 torque_on_j;  ///< [N m] about the centre of j
};

// Always inlined: the pair and wall loops then specialise it (a wall has v_j = ω_j = 0).
[[gnu::always_inline]] inline ContactForce sphere_contact(const ContactModel& m, double friction,
                                                          const Vec3& n, double overlap, double r_i,
                                                          double r_j, const Vec3& v_i,
                                                          const Vec3& v_j, const Vec3& w_i,
                                                          const Vec3& w_j, double m_eff, double dt,
                                                          Vec3& shear) {
  const Vec3 v_r = v_i - v_j;
  const double v_n = v_r.dot(n);
  const double eta_n = m.damping_per_sqrt_mass * std::sqrt(m_eff);
  const double f_spring = m.kn * overlap;
  const Vec3 f_normal = -(f_spring + eta_n * v_n) * n;

  const Vec3 v_c = v_r + (r_i * w_i + r_j * w_j).cross(n);
  const Vec3 v_t = v_c - v_c.dot(n) * n;
  const TangentialCoefficients tc{m.kt, m.tangential_damping_ratio * eta_n, friction};
  const Vec3 f_t = tangential_force(tc, n, v_t, f_spring, dt, shear);

  const Vec3 n_cross_ft = n.cross(f_t);
  return {f_normal + f_t, r_i * n_cross_ft, r_j * n_cross_ft};
}

}  // namespace hotbed::contact
