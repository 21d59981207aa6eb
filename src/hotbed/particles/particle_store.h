#pragma once
// Structure-of-arrays store of the spheres. Index i is the particle's identity for the whole
// run (it is never reordered), so contact keys, outputs and checkpoints use it directly.
//
// Fields (SI): position x [m], velocity v [m/s], angular velocity ω [rad/s], force [N],
// torque [N m] about the sphere centre, radius [m], mass [kg], moment of inertia
// I = (2/5) m r² [kg m²], temperature [K], material index, body (−1: free sphere, else the
// index of its rigid agglomerate in BodyStore).

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "hotbed/core/vec3.h"

namespace hotbed::particles {

class ParticleStore {
 public:
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<Vec3> angular_velocity;
  std::vector<Vec3> force;
  std::vector<Vec3> torque;
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> inertia;
  std::vector<double> temperature;
  std::vector<std::int32_t> material;
  std::vector<std::int32_t> body;

  std::size_t size() const { return radius.size(); }

  /// Appends a free sphere at rest-state quantities given; returns its index.
  std::size_t add(const Vec3& x, const Vec3& v, const Vec3& w, double r, double density,
                  double temperature_k, int material_index);

  /// Calls visit(name, span) for every vector field, then visit(name, span) for every scalar
  /// double field, then for every int32 field. Writers and checkpoints iterate this list.
  template <typename Visitor>
  void for_each_field(Visitor&& visit) {
    visit("position", std::span<Vec3>(position));
    visit("velocity", std::span<Vec3>(velocity));
    visit("angular_velocity", std::span<Vec3>(angular_velocity));
    visit("force", std::span<Vec3>(force));
    visit("torque", std::span<Vec3>(torque));
    visit("radius", std::span<double>(radius));
    visit("mass", std::span<double>(mass));
    visit("inertia", std::span<double>(inertia));
    visit("temperature", std::span<double>(temperature));
    visit("material", std::span<std::int32_t>(material));
    visit("body", std::span<std::int32_t>(body));
  }

  /// Resizes every field to n (new entries zero; body −1).
  void resize(std::size_t n);
};

}  // namespace hotbed::particles
