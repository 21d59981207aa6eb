#pragma once
// Structure-of-arrays store of the rigid multi-sphere agglomerates (DESIGN.md §3). Free spheres
// are not bodies. Body indices are compact (0 … size()−1); removing bodies shifts the later
// ones down and rewrites ParticleStore::body of their members.
//
// Per body (SI): mass m [kg]; centre of mass x_c [m]; velocity V [m/s]; angular momentum L
// about x_c, world frame [kg m²/s]; angular velocity ω, world frame [rad/s]; orientation q
// (body → world unit quaternion, stored as (w, x, y, z)); principal moments of inertia in the
// body frame [kg m²]; force F [N] and torque T about x_c [N m] gathered from the members.
// Members in CSR form: body b owns member_particle[member_begin[b] … member_begin[b+1]) with
// body-frame offsets member_offset[…] = b_k [m], so x_k = x_c + R(q) b_k.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "hotbed/bodies/mass_properties.h"
#include "hotbed/bodies/rigid_kinematics.h"
#include "hotbed/core/error.h"
#include "hotbed/core/vec3.h"
#include "hotbed/particles/particle_store.h"

namespace hotbed::bodies {

class BodyStore {
 public:
  // One entry per body.
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<Vec3> angular_momentum;
  std::vector<Vec3> angular_velocity;
  std::vector<Vec3> principal_inertia;
  std::vector<Vec3> force;
  std::vector<Vec3> torque;
  std::vector<Vec4> orientation;
  std::vector<double> mass;
  // size() + 1 entries, member_begin[0] = 0.
  std::vector<std::int32_t> member_begin{0};
  // One entry per member, grouped by body.
  std::vector<Vec3> member_offset;
  std::vector<std::int32_t> member_particle;

  /// Number of bodies.
  std::size_t size() const { return mass.size(); }
  /// Number of member spheres over all bodies.
  std::size_t member_count() const { return member_particle.size(); }

  /// Particle indices of body b's members.
  std::span<const std::int32_t> members(std::size_t b) const {
    return {member_particle.data() + member_begin[b],
            static_cast<std::size_t>(member_begin[b + 1] - member_begin[b])};
  }
  /// Body-frame offsets b_k of body b's members [m], in the order of members(b).
  std::span<const Vec3> offsets(std::size_t b) const {
    return {member_offset.data() + member_begin[b],
            static_cast<std::size_t>(member_begin[b + 1] - member_begin[b])};
  }
  /// Orientation of body b as an Eigen quaternion (body → world).
  Quat quaternion(std::size_t b) const { return to_quat(orientation[b]); }

  /// Appends a body with the mass properties `props` of the particles `members` (same order),
  /// centre velocity [m/s] and world angular momentum [kg m²/s]; ω follows from L. Sets
  /// ParticleStore::body of the members, which must be free spheres; force and torque start at
  /// zero. Member kinematics are left to the caller. Returns the new body's index.
  int add(const MassProperties& props, std::span<const std::int32_t> members,
          const Vec3& velocity_c, const Vec3& angular_momentum_c,
          particles::ParticleStore& particles);

  /// Removes the bodies listed (any order, duplicates ignored); their members become free
  /// spheres (body −1) and keep their current kinematics. Later bodies move down to keep
  /// indices compact, and their members' ParticleStore::body is rewritten.
  void remove(std::span<const std::int32_t> bodies, particles::ParticleStore& particles);

  /// Resizes to n bodies and m members (new entries zero, identity orientation); for loading.
  void resize(std::size_t n_bodies, std::size_t n_members);

  /// Checks the CSR layout, field lengths, member ↔ ParticleStore::body agreement, positive
  /// mass and inertia and unit quaternions (to 1e-12); names the first problem found.
  Status check(const particles::ParticleStore& particles) const;

  /// Calls visit(name, span) for every field: per-body Vec3 fields, the orientation (Vec4,
  /// (w, x, y, z)), mass (double), member_begin (int32, size() + 1 entries), then the
  /// per-member fields member_offset (Vec3) and member_particle (int32). Writers and
  /// checkpoints iterate this list; span lengths tell the three groups apart.
  template <typename Visitor>
  void for_each_field(Visitor&& visit) {
    visit_fields(*this, visit);
  }
  /// Read-only variant (spans of const elements).
  template <typename Visitor>
  void for_each_field(Visitor&& visit) const {
    visit_fields(*this, visit);
  }

 private:
  template <typename Self, typename Visitor>
  static void visit_fields(Self& self, Visitor& visit) {
    visit("position", std::span(self.position));
    visit("velocity", std::span(self.velocity));
    visit("angular_momentum", std::span(self.angular_momentum));
    visit("angular_velocity", std::span(self.angular_velocity));
    visit("principal_inertia", std::span(self.principal_inertia));
    visit("force", std::span(self.force));
    visit("torque", std::span(self.torque));
    visit("orientation", std::span(self.orientation));
    visit("mass", std::span(self.mass));
    visit("member_begin", std::span(self.member_begin));
    visit("member_offset", std::span(self.member_offset));
    visit("member_particle", std::span(self.member_particle));
  }
};

}  // namespace hotbed::bodies
