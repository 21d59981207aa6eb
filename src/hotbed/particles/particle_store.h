#pragma once
// Structure-of-arrays store of the spheres: one array per scalar field and three per vector
// field (core/vec3_column.h: x, y and z each contiguous and aligned), the layout the kernels
// load with vector instructions. The engine reorders the spheres in memory now and
// then (spatial sorting, so that neighbours share cache lines and threads own compact slabs);
// `id` is the identity that never changes: the sphere's index in the order the case created
// it. Outputs are written in id order.
//
// Fields (SI): id, position x [m], velocity v [m/s], angular velocity ω [rad/s], force [N],
// torque [N m] about the sphere centre, radius [m], mass [kg], moment of inertia
// I = (2/5) m r² [kg m²], temperature [K], material index, body (−1: free sphere, else the
// index of its rigid agglomerate in BodyStore). With gas, the drag of the current CFD step
// (coupling/drag_coupling.h): drag_coefficient c [kg/s], gas_velocity U at the sphere [m/s] and
// velocity_sum Σ v Δt over the step's DEM sub-steps [m]. With the energy equation, the heat
// exchange of the current CFD step (energy/heat_coupling.h): heat_coefficient h A [W/K],
// gas_temperature T_g at the sphere [K] and heat_sum, the heat the sphere took from the gas
// over the step's DEM sub-steps [J].

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "hotbed/core/vec3.h"
#include "hotbed/core/vec3_column.h"

namespace hotbed::particles {

class ParticleStore {
 public:
  Vec3Column position;
  Vec3Column velocity;
  Vec3Column angular_velocity;
  Vec3Column force;
  Vec3Column torque;
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> inertia;
  std::vector<double> temperature;
  std::vector<std::int32_t> material;
  std::vector<std::int32_t> body;
  std::vector<std::int32_t> id;
  Vec3Column gas_velocity;
  Vec3Column velocity_sum;
  std::vector<double> drag_coefficient;
  std::vector<double> heat_coefficient;
  std::vector<double> gas_temperature;
  std::vector<double> heat_sum;

  std::size_t size() const { return radius.size(); }

  /// Appends a free sphere at rest-state quantities given; returns its index.
  std::size_t add(const Vec3& x, const Vec3& v, const Vec3& w, double r, double density,
                  double temperature_k, int material_index);

  /// Calls visit(name, column) for every vector field (a Vec3Column), then visit(name, span)
  /// for every scalar double field, then for every int32 field. Writers and checkpoints
  /// iterate this list.
  template <typename Visitor>
  void for_each_field(Visitor&& visit) {
    visit("position", position);
    visit("velocity", velocity);
    visit("angular_velocity", angular_velocity);
    visit("force", force);
    visit("torque", torque);
    visit("gas_velocity", gas_velocity);
    visit("velocity_sum", velocity_sum);
    visit("radius", std::span<double>(radius));
    visit("mass", std::span<double>(mass));
    visit("inertia", std::span<double>(inertia));
    visit("temperature", std::span<double>(temperature));
    visit("drag_coefficient", std::span<double>(drag_coefficient));
    visit("heat_coefficient", std::span<double>(heat_coefficient));
    visit("gas_temperature", std::span<double>(gas_temperature));
    visit("heat_sum", std::span<double>(heat_sum));
    visit("material", std::span<std::int32_t>(material));
    visit("body", std::span<std::int32_t>(body));
    visit("id", std::span<std::int32_t>(id));
  }

  /// Reorders the spheres: new position k holds the sphere that was at old_of_new[k].
  void permute(std::span<const std::int32_t> old_of_new);

  /// Keeps only the spheres listed, in the order listed: new position k holds the sphere that
  /// was at old_of_new[k]; the others are gone (e.g. elutriated).
  void select(std::span<const std::int32_t> old_of_new);

  /// One past the largest id (0 when empty): the size of a table indexed by sphere id, which
  /// the engine's reordering and the spheres leaving do not disturb.
  std::size_t id_bound() const;

  /// Indices of the spheres in id order: result[k] is the current index of the sphere with the
  /// k-th smallest id; while no sphere has left, that is result[id] = current index.
  std::vector<std::int32_t> index_by_id() const;

  /// Resizes every field to n (new entries zero; body −1; id = index).
  void resize(std::size_t n);
};

}  // namespace hotbed::particles
