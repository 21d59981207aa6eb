#include "hotbed/sim/elutriation.h"

#include <algorithm>
#include <cstddef>

namespace hotbed::sim {

std::vector<std::int32_t> remove_elutriated(SimulationState& s, double outlet) {
  auto& p = s.particles;
  const std::size_t n = p.size();
  std::vector<std::uint8_t> leaving(n, 0);
  std::vector<std::int32_t> leaving_bodies;
  bool any = false;
  for (std::size_t b = 0; b < s.bodies.size(); ++b) {
    if (!above_outlet(s.bodies.position[b].z(), outlet)) continue;
    leaving_bodies.push_back(static_cast<std::int32_t>(b));
    for (std::int32_t m : s.bodies.members(b)) leaving[static_cast<std::size_t>(m)] = 1;
    any = true;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (p.body[i] >= 0 || !above_outlet(p.position[i].z(), outlet)) continue;
    leaving[i] = 1;
    any = true;
  }
  if (!any) return {};

  // Records in id order, so that they do not depend on the engine's memory order.
  const std::size_t first = s.elutriated.size();
  for (std::size_t i = 0; i < n; ++i)
    if (leaving[i])
      s.elutriated.push_back({p.id[i], s.time, p.mass[i], p.temperature[i], p.material[i]});
  std::sort(s.elutriated.begin() + static_cast<std::ptrdiff_t>(first), s.elutriated.end(),
            [](const auto& a, const auto& b) { return a.id < b.id; });

  s.bodies.remove(leaving_bodies, p);  // their members become free spheres, then leave
  std::vector<std::int32_t> old_of_new;
  std::vector<std::int32_t> new_of_old(n, -1);
  old_of_new.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (leaving[i]) continue;
    new_of_old[i] = static_cast<std::int32_t>(old_of_new.size());
    old_of_new.push_back(static_cast<std::int32_t>(i));
  }
  p.select(old_of_new);
  s.walls.reorder(old_of_new);
  for (auto& member : s.bodies.member_particle) member = new_of_old[member];
  return new_of_old;
}

double elutriated_mass(const SimulationState& s) {
  double m = 0.0;
  for (const particles::ElutriatedSphere& e : s.elutriated) m += e.mass;
  return m;
}

}  // namespace hotbed::sim
