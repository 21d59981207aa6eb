#pragma once
// A contact law composed of three sub-models, in the manner of LAMMPS' granular sub-models
// (granular_model, gran_sub_mod_*): a normal spring (normal_spring_dashpot.h, normal_hertz.h),
// a damping (damping_models.h) and a tangential history (tangential_history.h,
// tangential_mindlin.h). The kernels below are written once over the law; the pair and wall
// loops are templates over it, chosen once per run (law_registry.h).
//
// Per contact, with unit normal n (i → j), overlap δ > 0 [m], R* [m], m* [kg]:
//   spring   (f_s, S_n)   = Normal::spring(δ, R*)              f_s ≥ 0 [N], S_n [N/m]
//   dashpots η_n, η_t     = Damping::normal(S_n, d), Damping::tangential(η_n, S_t, d), with
//                           d = Damping::pair_constant(m*) kept per neighbour-list entry
//   normal force on i       −(f_s + η_n v_n) n,   v_n = (v_i − v_j)·n
//   tangential              S_t = Tangential::stiffness(δ, R*); the history rotated into the
//                           tangent plane, then Tangential::force(S_t, η_t, μ f_s, v_t)
//   torques                 (r_i n) × f_t on i, (r_j n) × f_t on j
// A wall is sphere j of infinite mass at rest (v_j = ω_j = 0, r_j = 0, m* = m_i, R* = r_i).

#include <Eigen/Core>

#include "hotbed/contact/collision_numbers.h"
#include "hotbed/contact/pair_coefficients.h"
#include "hotbed/contact/tangent_rotation.h"
#include "hotbed/core/vec3.h"

namespace hotbed::contact {

template <typename NormalModel, typename DampingModel, typename TangentialModel>
struct ContactLaw {
  using Normal = NormalModel;
  using Damping = DampingModel;
  using Tangential = TangentialModel;
};

template <typename V>
struct BasicContactForce {
  V force_on_i;   ///< [N]
  V torque_on_i;  ///< [N m] about the centre of i
  V torque_on_j;  ///< [N m] about the centre of j
};
using ContactForce = BasicContactForce<Vec3>;

/// Reduced radius R* = r_i r_j/(r_i + r_j) [m].
inline double reduced_radius(double r_i, double r_j) { return r_i * r_j / (r_i + r_j); }

/// One sphere–sphere contact under the law; updates the tangential history `shear` in place.
/// `damping` is Law::Damping::pair_constant(c, m*). V: Vec3, or PlainVec3 in batched loops
/// (plain_vec3.h), with the same result to the bit.
template <typename Law, typename V = Vec3>
[[gnu::always_inline]] inline BasicContactForce<V> pair_contact(
    const PairCoefficients& c, const V& n, double overlap, double r_i, double r_j, const V& v_i,
    const V& v_j, const V& w_i, const V& w_j, double damping, double r_eff, double dt, V& shear) {
  const V v_r = v_i - v_j;
  const double v_n = v_r.dot(n);
  const NormalSpring spring = Law::Normal::spring(c, overlap, r_eff);
  const double eta_n = Law::Damping::normal(c, spring, damping);
  const V f_normal = -(spring.force + eta_n * v_n) * n;

  const V v_c = v_r + (r_i * w_i + r_j * w_j).cross(n);
  const V v_t = v_c - v_c.dot(n) * n;
  const double s_t = Law::Tangential::stiffness(c, overlap, r_eff);
  const double eta_t = Law::Damping::tangential(c, eta_n, s_t, damping);
  rotate_into_tangent_plane(n, shear);
  const V f_t = Law::Tangential::force(s_t, eta_t, c.friction * spring.force, v_t, dt, shear);

  const V n_cross_ft = n.cross(f_t);
  return {f_normal + f_t, r_i * n_cross_ft, r_j * n_cross_ft};
}

/// Adds to `force` [N] and `torque` [N m] the contact of a sphere (radius r [m], damping
/// constant Law::Damping::pair_constant(c, m_i), velocity v, angular velocity w) with the plane
/// whose unit normal from the sphere towards the wall is outward · e_Axis; δ > 0 [m]. The normal
/// never turns, so the history needs no rotation and only its two tangential components are stored;
/// working component by component keeps the sphere's vectors out of memory round trips.
template <typename Law, int Axis>
[[gnu::always_inline]] inline void plane_contact(const PairCoefficients& c, double outward,
                                                 double overlap, double r, double damping,
                                                 const Vec3& v, const Vec3& w, double dt,
                                                 Vec3& shear, Vec3& force, Vec3& torque) {
  constexpr int a1 = (Axis + 1) % 3, a2 = (Axis + 2) % 3;
  const double v_n = outward * v[Axis];
  const NormalSpring spring = Law::Normal::spring(c, overlap, r);
  const double eta_n = Law::Damping::normal(c, spring, damping);
  // (r ω) × n has no component along n: only the two tangential axes move.
  const Eigen::Vector2d v_t(v[a1] + r * outward * w[a2], v[a2] - r * outward * w[a1]);
  Eigen::Vector2d stored(shear[a1], shear[a2]);
  const double s_t = Law::Tangential::stiffness(c, overlap, r);
  const double eta_t = Law::Damping::tangential(c, eta_n, s_t, damping);
  const Eigen::Vector2d f_t =
      Law::Tangential::force(s_t, eta_t, c.friction * spring.force, v_t, dt, stored);
  shear[Axis] = 0.0;
  shear[a1] = stored[0];
  shear[a2] = stored[1];
  force[Axis] -= (spring.force + eta_n * v_n) * outward;
  force[a1] += f_t[0];
  force[a2] += f_t[1];
  // (r n) × f_t with n = outward e_Axis.
  torque[a1] -= r * outward * f_t[1];
  torque[a2] += r * outward * f_t[0];
}

}  // namespace hotbed::contact
