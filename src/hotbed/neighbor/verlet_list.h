#pragma once
// Verlet neighbour list with a skin (half list: every pair once, stored under its lower index).
//
// A pair (i, j), i < j, is listed when |x_i − x_j| < r_i + r_j + skin. The list stays valid
// until some sphere has moved more than skin/2 since the build, so no contact can start
// between builds without being listed. Entry order is fixed by the particle indices and the
// grid (cells scanned in a fixed order, ascending indices inside a cell), so the list — and
// every force sum over it — does not depend on the thread count or the scheduling.

#include <cstdint>
#include <span>
#include <vector>

#include "hotbed/core/vec3.h"
#include "hotbed/core/vec3_column.h"

namespace hotbed::neighbor {

class VerletList {
 public:
  /// `lo`/`hi`: the box the grid covers (spheres outside still work, only slower).
  VerletList(const Vec3& lo, const Vec3& hi, double skin) : lo_(lo), hi_(hi), skin_(skin) {}

  /// Rebuilds from scratch with a cell grid.
  void build(std::span<const Vec3> positions, std::span<const double> radii);

  /// True when some sphere moved more than skin/2 since the last build (or there was none).
  bool needs_rebuild(const Vec3Column& positions) const;

  /// Neighbours j > i of sphere i.
  std::span<const std::int32_t> neighbors_of(int i) const {
    return {neighbors_.data() + offsets_[i], neighbors_.data() + offsets_[i + 1]};
  }
  /// First entry of i in the flat list; entry k of i is offset(i) + k.
  std::int64_t offset(int i) const { return offsets_[i]; }
  std::int64_t entries() const { return static_cast<std::int64_t>(neighbors_.size()); }
  int particles() const { return offsets_.empty() ? 0 : static_cast<int>(offsets_.size()) - 1; }
  double skin() const { return skin_; }
  std::int64_t builds() const { return builds_; }

  // The whole state, for checkpoints: restoring it reproduces the run bit for bit.
  std::vector<std::int64_t>& offsets() { return offsets_; }
  std::vector<std::int32_t>& neighbors() { return neighbors_; }
  Vec3Column& positions_at_build() { return x_build_; }
  const Vec3Column& positions_at_build() const { return x_build_; }
  const std::vector<std::int64_t>& offsets() const { return offsets_; }
  const std::vector<std::int32_t>& neighbors() const { return neighbors_; }

 private:
  Vec3 lo_, hi_;
  double skin_;
  std::vector<std::int64_t> offsets_;
  std::vector<std::int32_t> neighbors_;
  Vec3Column x_build_;
  std::int64_t builds_ = 0;
};

/// All pairs i < j with |x_i − x_j| < r_i + r_j + skin, by testing every pair (for tests).
std::vector<std::pair<int, int>> brute_force_pairs(std::span<const Vec3> positions,
                                                   std::span<const double> radii, double skin);

}  // namespace hotbed::neighbor
