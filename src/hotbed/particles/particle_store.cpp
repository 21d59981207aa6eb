#include "hotbed/particles/particle_store.h"

#include <algorithm>
#include <type_traits>

#include "hotbed/core/constants.h"

namespace hotbed::particles {

std::size_t ParticleStore::add(const Vec3& x, const Vec3& v, const Vec3& w, double r,
                               double density, double temperature_k, int material_index) {
  const double m = density * 4.0 / 3.0 * kPi * r * r * r;
  position.push_back(x);
  velocity.push_back(v);
  angular_velocity.push_back(w);
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(0.4 * m * r * r);
  temperature.push_back(temperature_k);
  material.push_back(material_index);
  body.push_back(-1);
  id.push_back(static_cast<std::int32_t>(id.size()));
  gas_velocity.push_back(Vec3::Zero());
  velocity_sum.push_back(Vec3::Zero());
  drag_coefficient.push_back(0.0);
  heat_coefficient.push_back(0.0);
  gas_temperature.push_back(0.0);
  heat_sum.push_back(0.0);
  return radius.size() - 1;
}

void ParticleStore::resize(std::size_t n) {
  position.resize(n, Vec3::Zero());
  velocity.resize(n, Vec3::Zero());
  angular_velocity.resize(n, Vec3::Zero());
  force.resize(n, Vec3::Zero());
  torque.resize(n, Vec3::Zero());
  radius.resize(n, 0.0);
  mass.resize(n, 0.0);
  inertia.resize(n, 0.0);
  temperature.resize(n, 0.0);
  material.resize(n, 0);
  body.resize(n, -1);
  gas_velocity.resize(n, Vec3::Zero());
  velocity_sum.resize(n, Vec3::Zero());
  drag_coefficient.resize(n, 0.0);
  heat_coefficient.resize(n, 0.0);
  gas_temperature.resize(n, 0.0);
  heat_sum.resize(n, 0.0);
  const std::size_t old = id.size();
  id.resize(n);
  for (std::size_t i = old; i < n; ++i) id[i] = static_cast<std::int32_t>(i);
}

void ParticleStore::permute(std::span<const std::int32_t> old_of_new) {
  select(old_of_new);  // every sphere listed: nothing dropped
}

void ParticleStore::select(std::span<const std::int32_t> old_of_new) {
  const std::size_t kept = old_of_new.size();
  const auto select_into = [&](auto& field, auto& selected) {
    for (std::size_t k = 0; k < kept; ++k) selected[k] = field[old_of_new[k]];
    std::copy(selected.begin(), selected.end(), field.begin());
  };
  for_each_field([&](const char*, auto&& field) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(field)>, Vec3Column>) {
      for (Column* c : {&field.x, &field.y, &field.z}) {
        Column selected(kept);
        select_into(*c, selected);
      }
    } else {
      using T = typename std::remove_cvref_t<decltype(field)>::element_type;
      std::vector<T> selected(kept);
      select_into(field, selected);
    }
  });
  resize(kept);  // drops the tail, which held copies
}

std::size_t ParticleStore::id_bound() const {
  std::int32_t max_id = -1;
  for (std::int32_t i : id) max_id = std::max(max_id, i);
  return static_cast<std::size_t>(max_id + 1);
}

std::vector<std::int32_t> ParticleStore::index_by_id() const {
  // Ids are unique and below the case's sphere count; the ones that left leave gaps.
  std::vector<std::int32_t> at(id_bound(), -1);
  for (std::size_t i = 0; i < id.size(); ++i) at[id[i]] = static_cast<std::int32_t>(i);
  std::vector<std::int32_t> index;
  index.reserve(id.size());
  for (std::int32_t i : at)
    if (i >= 0) index.push_back(i);
  return index;
}

}  // namespace hotbed::particles
