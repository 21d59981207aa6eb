#include "hotbed/stats/frame_stats.h"

#include <algorithm>
#include <limits>

namespace hotbed::stats {

std::vector<double> agglomerate_size_edges(int bins) {
  std::vector<double> edges;
  for (int b = 1; b <= bins; ++b) edges.push_back(b);
  edges.push_back(std::numeric_limits<double>::infinity());
  return edges;
}

FrameStats compute_frame_stats(const particles::ParticleStore& p, const contact::PairHistory& pairs,
                               const contact::WallHistory& walls, int size_bins) {
  FrameStats f;
  const std::size_t n = p.size();
  double ke = 0.0, t_sum = 0.0, t_max = 0.0;
  int body_count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ke += 0.5 * p.mass[i] * p.velocity[i].squaredNorm() +
          0.5 * p.inertia[i] * p.angular_velocity[i].squaredNorm();
    t_sum += p.temperature[i];
    t_max = std::max(t_max, p.temperature[i]);
    body_count = std::max(body_count, p.body[i] + 1);
  }
  f.kinetic_energy = ke;
  f.mean_particle_temperature = n ? t_sum / static_cast<double>(n) : 0.0;
  f.max_particle_temperature = t_max;
  for (std::uint8_t t : pairs.touching) f.contacts += t;
  f.wall_contacts = static_cast<decltype(f.wall_contacts)>(walls.contacts());

  // Spheres per body; free spheres are agglomerates of one.
  std::vector<std::int64_t> members(body_count, 0);
  std::int64_t free_spheres = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (p.body[i] >= 0)
      ++members[p.body[i]];
    else
      ++free_spheres;
  }
  const int bins = std::max(size_bins, 1);
  f.agglomerate_size.edges = agglomerate_size_edges(bins);
  std::vector<std::int64_t>& sizes = f.agglomerate_size.counts;
  sizes.assign(bins, 0);
  sizes[0] = free_spheres;
  f.largest_agglomerate = n ? 1 : 0;
  for (std::int64_t m : members) {
    if (m == 0) continue;
    sizes[std::min<std::int64_t>(m, bins) - 1] += 1;
    if (m < 2) continue;
    ++f.agglomerate_count;
    f.particles_in_agglomerates += m;
    f.largest_agglomerate = std::max(f.largest_agglomerate, m);
  }
  return f;
}

}  // namespace hotbed::stats
