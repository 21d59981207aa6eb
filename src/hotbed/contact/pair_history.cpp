#include "hotbed/contact/pair_history.h"

#include <algorithm>

namespace hotbed::contact {

void PairHistory::reset(std::size_t entries) {
  shear.assign(entries, Vec3::Zero());
  contact_time.assign(entries, 0.0);
  touching.assign(entries, 0);
}

void PairHistory::remap(const std::vector<std::int64_t>& old_offsets,
                        const std::vector<std::int32_t>& old_neighbors,
                        const neighbor::VerletList& list) {
  PairHistory next;
  next.reset(static_cast<std::size_t>(list.entries()));
  const int n = list.particles();
  const int old_n = old_offsets.empty() ? 0 : static_cast<int>(old_offsets.size()) - 1;
#pragma omp parallel for schedule(static)
  for (int i = 0; i < std::min(n, old_n); ++i) {
    const auto fresh = list.neighbors_of(i);
    for (std::int64_t k = old_offsets[i]; k < old_offsets[i + 1]; ++k) {
      if (!touching[k]) continue;
      for (std::size_t m = 0; m < fresh.size(); ++m) {
        if (fresh[m] != old_neighbors[k]) continue;
        const std::int64_t target = list.offset(i) + static_cast<std::int64_t>(m);
        next.shear[target] = shear[k];
        next.contact_time[target] = contact_time[k];
        next.touching[target] = 1;
        break;
      }
    }
  }
  *this = std::move(next);
}

}  // namespace hotbed::contact
