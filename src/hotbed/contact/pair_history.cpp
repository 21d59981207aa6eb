#include "hotbed/contact/pair_history.h"

#include <algorithm>

namespace hotbed::contact {

void PairHistory::reset(std::size_t entries) {
  shear.assign(entries, Vec3::Zero());
  contact_time.assign(entries, 0.0);
  touching.assign(entries, 0);
  neck_squared.assign(entries, 0.0);
  delta_max.assign(entries, 0.0);
  overlap_last.assign(entries, 0.0);
  overlap_before.assign(entries, 0.0);
}

void PairHistory::remap(const std::vector<std::int64_t>& old_offsets,
                        const std::vector<std::int32_t>& old_neighbors,
                        const std::vector<std::int32_t>& new_of_old,
                        const neighbor::VerletList& list) {
  PairHistory next;
  next.reset(static_cast<std::size_t>(list.entries()));
  const int old_n = old_offsets.empty() ? 0 : static_cast<int>(old_offsets.size()) - 1;
  const auto renumber = [&](int i) { return new_of_old.empty() ? i : new_of_old[i]; };
#pragma omp parallel for schedule(static)
  for (int i = 0; i < old_n; ++i) {
    for (std::int64_t k = old_offsets[i]; k < old_offsets[i + 1]; ++k) {
      if (!touching[k]) continue;
      // The new list keeps each pair under its lower (new) index. δt is the displacement of
      // the first sphere of the pair relative to the second, so it flips when they swap.
      const int ni = renumber(i), nj = renumber(old_neighbors[k]);
      if (ni < 0 || nj < 0) continue;  // a sphere of the pair has left the bed
      const int a = std::min(ni, nj), b = std::max(ni, nj);
      const double sign = ni < nj ? 1.0 : -1.0;
      const auto fresh = list.neighbors_of(a);
      for (std::size_t m = 0; m < fresh.size(); ++m) {
        if (fresh[m] != b) continue;
        const std::int64_t target = list.offset(a) + static_cast<std::int64_t>(m);
        next.shear[target] = sign * shear[k];
        next.contact_time[target] = contact_time[k];
        next.touching[target] = 1;
        next.neck_squared[target] = neck_squared[k];
        next.delta_max[target] = delta_max[k];
        next.overlap_last[target] = overlap_last[k];
        next.overlap_before[target] = overlap_before[k];
        break;
      }
    }
  }
  *this = std::move(next);
}

}  // namespace hotbed::contact
