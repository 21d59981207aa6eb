#include "hotbed/bodies/body_store.h"

#include <cmath>
#include <string>

namespace hotbed::bodies {

namespace {

// Keeps the entries whose flag is set, in order.
template <typename T>
void compact(std::vector<T>& values, const std::vector<char>& keep) {
  std::size_t out = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (keep[i]) values[out++] = values[i];
  }
  values.resize(out);
}

Error body_error(std::size_t b, const std::string& what) {
  return Error{"body store: body " + std::to_string(b) + ": " + what, {}};
}

}  // namespace

int BodyStore::add(const MassProperties& props, std::span<const std::int32_t> members,
                   const Vec3& velocity_c, const Vec3& angular_momentum_c,
                   particles::ParticleStore& particles) {
  const int b = static_cast<int>(size());
  position.push_back(props.center);
  velocity.push_back(velocity_c);
  angular_momentum.push_back(angular_momentum_c);
  angular_velocity.push_back(angular_velocity_from_momentum(
      props.orientation, props.principal_moments, angular_momentum_c));
  principal_inertia.push_back(props.principal_moments);
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  orientation.push_back(to_vec4(props.orientation));
  mass.push_back(props.mass);
  for (std::size_t k = 0; k < members.size(); ++k) {
    member_particle.push_back(members[k]);
    member_offset.push_back(props.offsets[k]);
    particles.body[members[k]] = b;
  }
  member_begin.push_back(static_cast<std::int32_t>(member_particle.size()));
  return b;
}

void BodyStore::remove(std::span<const std::int32_t> bodies, particles::ParticleStore& particles) {
  if (bodies.empty()) return;
  std::vector<char> keep_body(size(), 1);
  for (const std::int32_t b : bodies) keep_body[b] = 0;

  std::vector<char> keep_member(member_count(), 1);
  std::vector<std::int32_t> new_begin{0};
  for (std::size_t b = 0; b < size(); ++b) {
    const std::int32_t n = member_begin[b + 1] - member_begin[b];
    if (keep_body[b]) {
      new_begin.push_back(new_begin.back() + n);
      continue;
    }
    for (std::int32_t j = member_begin[b]; j < member_begin[b + 1]; ++j) {
      keep_member[j] = 0;
      particles.body[member_particle[j]] = -1;
    }
  }
  compact(position, keep_body);
  compact(velocity, keep_body);
  compact(angular_momentum, keep_body);
  compact(angular_velocity, keep_body);
  compact(principal_inertia, keep_body);
  compact(force, keep_body);
  compact(torque, keep_body);
  compact(orientation, keep_body);
  compact(mass, keep_body);
  compact(member_offset, keep_member);
  compact(member_particle, keep_member);
  member_begin = std::move(new_begin);

  for (std::size_t b = 0; b < size(); ++b) {
    for (const std::int32_t k : members(b)) particles.body[k] = static_cast<std::int32_t>(b);
  }
}

void BodyStore::resize(std::size_t n_bodies, std::size_t n_members) {
  position.resize(n_bodies, Vec3::Zero());
  velocity.resize(n_bodies, Vec3::Zero());
  angular_momentum.resize(n_bodies, Vec3::Zero());
  angular_velocity.resize(n_bodies, Vec3::Zero());
  principal_inertia.resize(n_bodies, Vec3::Zero());
  force.resize(n_bodies, Vec3::Zero());
  torque.resize(n_bodies, Vec3::Zero());
  orientation.resize(n_bodies, Vec4(1.0, 0.0, 0.0, 0.0));
  mass.resize(n_bodies, 0.0);
  member_begin.resize(n_bodies + 1, static_cast<std::int32_t>(n_members));
  member_begin[0] = 0;
  member_offset.resize(n_members, Vec3::Zero());
  member_particle.resize(n_members, 0);
}

Status BodyStore::check(const particles::ParticleStore& particles) const {
  const std::size_t n = size();
  const bool lengths_ok =
      position.size() == n && velocity.size() == n && angular_momentum.size() == n &&
      angular_velocity.size() == n && principal_inertia.size() == n && force.size() == n &&
      torque.size() == n && orientation.size() == n && member_begin.size() == n + 1 &&
      member_offset.size() == member_particle.size();
  if (!lengths_ok) return Error{"body store: field lengths disagree", {}};
  if (member_begin[0] != 0 ||
      member_begin[n] != static_cast<std::int32_t>(member_particle.size())) {
    return Error{
        "body store: member_begin must run from 0 to " + std::to_string(member_particle.size()),
        {}};
  }
  std::vector<char> is_member(particles.size(), 0);
  for (std::size_t b = 0; b < n; ++b) {
    if (member_begin[b + 1] <= member_begin[b]) return body_error(b, "has no members");
    if (!(mass[b] > 0.0)) return body_error(b, "mass must be > 0, got " + std::to_string(mass[b]));
    if (!(principal_inertia[b].minCoeff() > 0.0)) {
      return body_error(b, "principal moments of inertia must be > 0");
    }
    if (std::abs(orientation[b].norm() - 1.0) > 1e-12) {
      return body_error(b, "orientation is not a unit quaternion");
    }
    for (const std::int32_t k : members(b)) {
      if (k < 0 || static_cast<std::size_t>(k) >= particles.size()) {
        return body_error(b, "member particle " + std::to_string(k) + " out of range");
      }
      if (particles.body[k] != static_cast<std::int32_t>(b)) {
        return body_error(b, "member particle " + std::to_string(k) + " has body " +
                                 std::to_string(particles.body[k]));
      }
      if (is_member[k]) return body_error(b, "lists particle " + std::to_string(k) + " twice");
      is_member[k] = 1;
    }
  }
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particles.body[i] != -1 && !is_member[i]) {
      return Error{"body store: particle " + std::to_string(i) + " has body " +
                       std::to_string(particles.body[i]) + " but is no body's member",
                   {}};
    }
  }
  return {};
}

}  // namespace hotbed::bodies
