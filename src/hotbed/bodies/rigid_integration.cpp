#include "hotbed/bodies/rigid_integration.h"

#include <cstdint>

namespace hotbed::bodies {

namespace {

// Signed loop index for OpenMP.
using Index = std::int64_t;

// Below this many bodies a parallel region costs more than the work it shares.
constexpr Index kParallelBodies = 256;

Index body_count(const BodyStore& bodies) { return static_cast<Index>(bodies.size()); }

}  // namespace

void update_members(const BodyStore& bodies, particles::ParticleStore& particles, std::size_t b) {
  const Mat3 rotation = bodies.quaternion(b).toRotationMatrix();
  const auto members = bodies.members(b);
  const auto offsets = bodies.offsets(b);
  for (std::size_t j = 0; j < members.size(); ++j) {
    const Vec3 d = rotation * offsets[j];
    const std::int32_t k = members[j];
    particles.position[k] = bodies.position[b] + d;
    particles.velocity[k] = bodies.velocity[b] + bodies.angular_velocity[b].cross(d);
    particles.angular_velocity[k] = bodies.angular_velocity[b];
  }
}

void update_member_velocities(const BodyStore& bodies, particles::ParticleStore& particles,
                              std::size_t b) {
  const Mat3 rotation = bodies.quaternion(b).toRotationMatrix();
  const auto members = bodies.members(b);
  const auto offsets = bodies.offsets(b);
  for (std::size_t j = 0; j < members.size(); ++j) {
    const Vec3 d = rotation * offsets[j];
    const std::int32_t k = members[j];
    particles.velocity[k] = bodies.velocity[b] + bodies.angular_velocity[b].cross(d);
    particles.angular_velocity[k] = bodies.angular_velocity[b];
  }
}

double freeze_rotation(BodyStore& bodies, particles::ParticleStore& particles, std::size_t b) {
  const double energy = rotational_energy(bodies.quaternion(b), bodies.principal_inertia[b],
                                          bodies.angular_momentum[b]);
  bodies.angular_momentum[b] = Vec3::Zero();
  bodies.angular_velocity[b] = Vec3::Zero();
  update_member_velocities(bodies, particles, b);
  return energy;
}

void initial_integrate(BodyStore& bodies, particles::ParticleStore& particles, double dt,
                       BodyRotation rotation) {
  const Index n = body_count(bodies);
#pragma omp parallel for schedule(static) if (n >= kParallelBodies)
  for (Index i = 0; i < n; ++i) {
    const auto b = static_cast<std::size_t>(i);
    bodies.velocity[b] += (0.5 * dt / bodies.mass[b]) * bodies.force[b];
    bodies.position[b] += dt * bodies.velocity[b];
    if (rotation == BodyRotation::kFrozen) {
      update_members(bodies, particles, b);
      continue;
    }
    bodies.angular_momentum[b] += (0.5 * dt) * bodies.torque[b];
    const Quat q = free_rotation(bodies.quaternion(b), bodies.angular_momentum[b],
                                 bodies.principal_inertia[b], dt);
    bodies.orientation[b] = to_vec4(q);
    bodies.angular_velocity[b] =
        angular_velocity_from_momentum(q, bodies.principal_inertia[b], bodies.angular_momentum[b]);
    update_members(bodies, particles, b);
  }
}

void gather_forces(BodyStore& bodies, const particles::ParticleStore& particles, std::size_t b) {
  Vec3 force = Vec3::Zero();
  Vec3 torque = Vec3::Zero();
  for (const std::int32_t k : bodies.members(b)) {
    const Vec3& f = particles.force[k];
    force += f;
    torque += (particles.position[k] - bodies.position[b]).cross(f) + particles.torque[k];
  }
  bodies.force[b] = force;
  bodies.torque[b] = torque;
}

void gather_forces(BodyStore& bodies, const particles::ParticleStore& particles) {
  const Index n = body_count(bodies);
#pragma omp parallel for schedule(static) if (n >= kParallelBodies)
  for (Index i = 0; i < n; ++i) gather_forces(bodies, particles, static_cast<std::size_t>(i));
}

void final_integrate(BodyStore& bodies, particles::ParticleStore& particles, double dt,
                     BodyRotation rotation) {
  const Index n = body_count(bodies);
#pragma omp parallel for schedule(static) if (n >= kParallelBodies)
  for (Index i = 0; i < n; ++i) {
    const auto b = static_cast<std::size_t>(i);
    bodies.velocity[b] += (0.5 * dt / bodies.mass[b]) * bodies.force[b];
    if (rotation == BodyRotation::kFrozen) {
      update_member_velocities(bodies, particles, b);
      continue;
    }
    bodies.angular_momentum[b] += (0.5 * dt) * bodies.torque[b];
    bodies.angular_velocity[b] = angular_velocity_from_momentum(
        bodies.quaternion(b), bodies.principal_inertia[b], bodies.angular_momentum[b]);
    update_member_velocities(bodies, particles, b);
  }
}

double kinetic_energy(const BodyStore& bodies, std::size_t b) {
  return 0.5 * bodies.mass[b] * bodies.velocity[b].squaredNorm() +
         rotational_energy(bodies.quaternion(b), bodies.principal_inertia[b],
                           bodies.angular_momentum[b]);
}

}  // namespace hotbed::bodies
