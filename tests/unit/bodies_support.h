#pragma once
// Shared set-up for the bodies tests: clumps of touching spheres and particle-level sums that
// do not go through the body store.

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "hotbed/bodies/body_store.h"
#include "hotbed/bodies/multisphere_merge.h"
#include "hotbed/bodies/rigid_integration.h"
#include "hotbed/core/vec3.h"
#include "hotbed/particles/particle_store.h"

namespace bodies_support {

using hotbed::Mat3;
using hotbed::Quat;
using hotbed::Vec3;
using hotbed::bodies::BodyStore;
using hotbed::particles::ParticleStore;

inline constexpr double kDensity = 920.0;  // polyethylene [kg/m³]

/// Centres of a chain of touching spheres: each next one touches the previous along `dirs`.
inline std::vector<Vec3> chain(const Vec3& start, const std::vector<double>& radii,
                               const std::vector<Vec3>& dirs) {
  std::vector<Vec3> x{start};
  for (std::size_t k = 1; k < radii.size(); ++k) {
    x.push_back(x.back() + (radii[k - 1] + radii[k]) * dirs[k - 1].normalized());
  }
  return x;
}

/// An asymmetric 4-sphere clump (three distinct principal moments), members not coplanar.
inline std::vector<double> clump_radii() { return {5.0e-4, 4.0e-4, 4.5e-4, 3.5e-4}; }
inline std::vector<Vec3> clump_positions(const Vec3& start) {
  return chain(start, clump_radii(),
               {Vec3(1.0, 0.2, 0.0), Vec3(0.1, 1.0, 0.3), Vec3(-0.4, 0.3, 1.0)});
}

/// Adds free spheres; returns their indices.
inline std::vector<int> add_spheres(ParticleStore& p, const std::vector<Vec3>& x,
                                    const std::vector<double>& r) {
  std::vector<int> ids;
  for (std::size_t k = 0; k < x.size(); ++k) {
    ids.push_back(
        static_cast<int>(p.add(x[k], Vec3::Zero(), Vec3::Zero(), r[k], kDensity, 368.15, 0)));
  }
  return ids;
}

/// Glues spheres at rest into a body, then gives it centre velocity v and world ω.
inline int make_body(BodyStore& bodies, ParticleStore& p, const std::vector<Vec3>& x,
                     const std::vector<double>& r, const Vec3& v, const Vec3& w) {
  const auto glued = hotbed::bodies::glue(bodies, p, add_spheres(p, x, r));
  EXPECT_TRUE(glued.ok());
  const auto b = static_cast<std::size_t>(glued->body);
  const Quat q = bodies.quaternion(b);
  const Mat3 rot = q.toRotationMatrix();
  const Mat3 inertia = rot * bodies.principal_inertia[b].asDiagonal() * rot.transpose();
  bodies.velocity[b] = v;
  bodies.angular_momentum[b] = inertia * w;
  bodies.angular_velocity[b] = w;
  hotbed::bodies::update_members(bodies, p, b);
  return glued->body;
}

/// Σ m_k v_k over all particles [kg m/s].
inline Vec3 linear_momentum(const ParticleStore& p) {
  Vec3 s = Vec3::Zero();
  for (std::size_t k = 0; k < p.size(); ++k) s += p.mass[k] * p.velocity[k];
  return s;
}

/// Σ [m_k x_k × v_k + (2/5) m_k r_k² ω_k] over all particles, about the origin [kg m²/s].
inline Vec3 angular_momentum_origin(const ParticleStore& p) {
  Vec3 s = Vec3::Zero();
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double own = 0.4 * p.mass[k] * p.radius[k] * p.radius[k];
    s += p.mass[k] * p.position[k].cross(p.velocity[k]) + own * p.angular_velocity[k];
  }
  return s;
}

/// Σ [½ m_k |v_k|² + ½ (2/5) m_k r_k² |ω_k|²] over all particles [J].
inline double kinetic_energy(const ParticleStore& p) {
  double e = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double own = 0.4 * p.mass[k] * p.radius[k] * p.radius[k];
    e += 0.5 * p.mass[k] * p.velocity[k].squaredNorm() +
         0.5 * own * p.angular_velocity[k].squaredNorm();
  }
  return e;
}

}  // namespace bodies_support
