#include "hotbed/sim/bed_picture.h"

#include <algorithm>

#include "hotbed/particles/particle_store.h"

namespace hotbed::sim {

BedPicture bed_picture(const particles::ParticleStore& p, double time, double width,
                       double height) {
  BedPicture out;
  out.time = time;
  out.width = width;
  out.height = height;
  const std::size_t n = p.size();
  std::int32_t bodies = 0;
  for (std::size_t i = 0; i < n; ++i) bodies = std::max(bodies, p.body[i] + 1);
  std::vector<std::int32_t> members(static_cast<std::size_t>(bodies), 0);
  for (std::size_t i = 0; i < n; ++i)
    if (p.body[i] >= 0) ++members[static_cast<std::size_t>(p.body[i])];
  out.x.resize(n);
  out.z.resize(n);
  out.radius.resize(n);
  out.temperature.resize(n);
  out.body_size.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.x[i] = static_cast<float>(p.position[i].x());
    out.z[i] = static_cast<float>(p.position[i].z());
    out.radius[i] = static_cast<float>(p.radius[i]);
    out.temperature[i] = static_cast<float>(p.temperature[i]);
    out.body_size[i] = p.body[i] >= 0 ? members[static_cast<std::size_t>(p.body[i])] : 1;
  }
  return out;
}

}  // namespace hotbed::sim
