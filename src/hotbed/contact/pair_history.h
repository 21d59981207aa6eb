#pragma once
// Per-pair contact state, stored entry by entry beside the Verlet list (DESIGN.md §3) and
// carried across neighbour rebuilds: a pair keeps its history as long as it stays in contact.
// Fields: shear — tangential displacement δt [m]; contact_time — time in contact [s];
// touching — 1 while the spheres overlap; with solid bridges (bridges/bridge_lifecycle.h)
// neck_squared — the bridge's neck x² [m²], delta_max — the largest overlap so far [m], and
// overlap_last, overlap_before — the overlap at the previous two steps in contact [m], from
// which the peak between the steps is interpolated (bridges/overlap_peak.h).

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "hotbed/core/vec3.h"
#include "hotbed/neighbor/verlet_list.h"

namespace hotbed::contact {

class PairHistory {
 public:
  std::vector<Vec3> shear;
  std::vector<double> contact_time;
  std::vector<std::uint8_t> touching;
  std::vector<double> neck_squared;
  std::vector<double> delta_max;
  std::vector<double> overlap_last;
  std::vector<double> overlap_before;

  std::size_t size() const { return touching.size(); }

  /// Sizes the history for a list, every pair not touching.
  void reset(std::size_t entries);

  /// Moves the state of every touching pair from the old list layout to the new one. Pairs
  /// that touch are always in both lists (they are closer than the cut-off). When the spheres
  /// were reordered in between, new_of_old[i] is the new index of old sphere i (empty: none;
  /// −1: the sphere is gone, and its pairs with it).
  void remap(const std::vector<std::int64_t>& old_offsets,
             const std::vector<std::int32_t>& old_neighbors,
             const std::vector<std::int32_t>& new_of_old, const neighbor::VerletList& list);

  /// Erases the history of entry k (the contact opened).
  void clear(std::int64_t k) {
    shear[k] = Vec3::Zero();
    contact_time[k] = 0.0;
    touching[k] = 0;
    neck_squared[k] = 0.0;
    delta_max[k] = 0.0;
    overlap_last[k] = 0.0;
    overlap_before[k] = 0.0;
  }

  /// Visits every field with its name (for checkpoints).
  template <typename Visitor>
  void for_each_field(Visitor&& visit) {
    visit("shear", std::span<Vec3>(shear));
    visit("contact_time", std::span<double>(contact_time));
    visit("touching", std::span<std::uint8_t>(touching));
    visit("neck_squared", std::span<double>(neck_squared));
    visit("delta_max", std::span<double>(delta_max));
    visit("overlap_last", std::span<double>(overlap_last));
    visit("overlap_before", std::span<double>(overlap_before));
  }

  /// Fields a checkpoint written before they existed lacks; they read as zero (a peak between
  /// the first two steps after the restart is then not interpolated).
  static bool optional_field(std::string_view name) {
    return name == "overlap_last" || name == "overlap_before";
  }
};

}  // namespace hotbed::contact
