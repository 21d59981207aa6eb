#include "hotbed/bodies/multisphere_merge.h"

#include <algorithm>
#include <cstdint>
#include <string>

#include "hotbed/bodies/mass_properties.h"
#include "hotbed/bodies/rigid_integration.h"
#include "hotbed/bodies/rigid_kinematics.h"

namespace hotbed::bodies {

namespace {

// A body or a free sphere taking part in a merge, with its momenta in the world frame.
struct Part {
  std::int32_t body = -1;  // −1: the free sphere `particle`
  std::int32_t particle = -1;
  double mass = 0.0;         // [kg]
  Vec3 position;             // centre of mass [m]
  Vec3 velocity;             // [m/s]
  Vec3 spin_momentum;        // about its own centre [kg m²/s]
  double spin_energy = 0.0;  // [J]
};

Part part_of(const BodyStore& bodies, const particles::ParticleStore& particles, int i) {
  Part p;
  p.body = particles.body[i];
  if (p.body >= 0) {
    const auto b = static_cast<std::size_t>(p.body);
    p.mass = bodies.mass[b];
    p.position = bodies.position[b];
    p.velocity = bodies.velocity[b];
    p.spin_momentum = bodies.angular_momentum[b];
    p.spin_energy =
        rotational_energy(bodies.quaternion(b), bodies.principal_inertia[b], p.spin_momentum);
    return p;
  }
  p.particle = i;
  p.mass = particles.mass[i];
  p.position = particles.position[i];
  p.velocity = particles.velocity[i];
  const double inertia = kSphereInertia * p.mass * particles.radius[i] * particles.radius[i];
  const Vec3& w = particles.angular_velocity[i];
  p.spin_momentum = inertia * w;
  p.spin_energy = 0.5 * inertia * w.squaredNorm();
  return p;
}

bool same_part(const Part& a, const Part& b) {
  return a.body >= 0 ? a.body == b.body : (b.body < 0 && a.particle == b.particle);
}

Result<MergeResult> merge_particles(BodyStore& bodies, particles::ParticleStore& particles,
                                    const std::vector<int>& ids, const char* caller) {
  if (ids.empty()) return Error{std::string(caller) + ": no particles given", {}};
  const int n = static_cast<int>(particles.size());
  for (std::size_t j = 0; j < ids.size(); ++j) {
    if (ids[j] < 0 || ids[j] >= n) {
      return Error{std::string(caller) + ": particle index " + std::to_string(ids[j]) + " (entry " +
                       std::to_string(j) + ") outside [0, " + std::to_string(n) + ")",
                   {}};
    }
  }

  // Distinct parts in order of first appearance, so the member order is reproducible.
  std::vector<Part> parts;
  for (const int i : ids) {
    const Part p = part_of(bodies, particles, i);
    const bool seen =
        std::any_of(parts.begin(), parts.end(), [&](const Part& q) { return same_part(p, q); });
    if (!seen) parts.push_back(p);
  }
  if (parts.size() == 1) {
    MergeResult unchanged;
    unchanged.body = parts[0].body;
    return unchanged;
  }

  std::vector<std::int32_t> members;
  std::vector<std::int32_t> old_bodies;
  double mass = 0.0;
  Vec3 moment = Vec3::Zero();
  Vec3 momentum = Vec3::Zero();
  for (const Part& p : parts) {
    if (p.body >= 0) {
      const auto own = bodies.members(static_cast<std::size_t>(p.body));
      members.insert(members.end(), own.begin(), own.end());
      old_bodies.push_back(p.body);
    } else {
      members.push_back(p.particle);
    }
    mass += p.mass;
    moment += p.mass * p.position;
    momentum += p.mass * p.velocity;
  }
  const Vec3 center = moment / mass;
  const Vec3 velocity = momentum / mass;

  Vec3 angular_momentum = Vec3::Zero();
  double energy_before = 0.0;
  for (const Part& p : parts) {
    const Vec3 dv = p.velocity - velocity;
    angular_momentum += p.spin_momentum + p.mass * (p.position - center).cross(dv);
    energy_before += 0.5 * p.mass * dv.squaredNorm() + p.spin_energy;
  }

  const MassProperties props = compute_mass_properties(particles, members);
  const double energy_after =
      rotational_energy(props.orientation, props.principal_moments, angular_momentum);
  double energy_lost = energy_before - energy_after;
  if (energy_lost < -kMergeEnergyTolerance * energy_before) {
    return Error{std::string(caller) + ": kinetic energy would rise by " +
                     std::to_string(-energy_lost) + " J (of " + std::to_string(energy_before) +
                     " J in the centre-of-mass frame)",
                 {}};
  }
  energy_lost = std::max(energy_lost, 0.0);

  bodies.remove(old_bodies, particles);
  const int b = bodies.add(props, members, velocity, angular_momentum, particles);
  update_member_velocities(bodies, particles, static_cast<std::size_t>(b));
  gather_forces(bodies, particles, static_cast<std::size_t>(b));

  MergeResult result;
  result.body = b;
  result.merged = true;
  result.energy_lost = energy_lost;
  result.energy_before = energy_before;
  return result;
}

}  // namespace

Result<MergeResult> merge(BodyStore& bodies, particles::ParticleStore& particles, int particle_a,
                          int particle_b) {
  return merge_particles(bodies, particles, {particle_a, particle_b}, "merge");
}

Result<MergeResult> glue(BodyStore& bodies, particles::ParticleStore& particles,
                         const std::vector<int>& particle_ids) {
  return merge_particles(bodies, particles, particle_ids, "glue");
}

}  // namespace hotbed::bodies
