#pragma once
// A uniform grid of cells over a box for finding spheres near a point while spheres are placed
// or checked one by one (insertion.h, placement_check.h): each cell holds the spheres whose
// centres lie in it as a linked list (head per cell, next per sphere). Points outside the box
// fall into its boundary cells.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hotbed/core/vec3.h"

namespace hotbed::particles {

/// A uniform grid of cells over a box, each holding the spheres whose centres lie in it as a
/// linked list (head per cell, next per sphere).
class SphereCellGrid {
 public:
  /// Grid sizes beyond this many cells use coarser cells, which stay correct, just slower.
  static constexpr std::size_t kMaxCells = std::size_t{1} << 22;

  /// A grid over [low, high] for `spheres` spheres, with cells at least `min_cell` (> 0) wide.
  SphereCellGrid(const Vec3& low, const Vec3& high, double min_cell, std::size_t spheres)
      : low_(low) {
    const Vec3 extent = high - low;
    const double max_cells = static_cast<double>(std::max(kMaxCells, 4 * spheres));
    double cell = min_cell;
    while (true) {
      double cells = 1.0;
      for (int a = 0; a < 3; ++a) {
        cells *= std::max(1.0, std::floor(extent[a] / cell));
      }
      if (cells <= max_cells) break;
      cell *= 2.0;
    }
    std::size_t cells = 1;
    for (int a = 0; a < 3; ++a) {
      dims_[a] = static_cast<std::int64_t>(std::max(1.0, std::floor(extent[a] / cell)));
      cells *= static_cast<std::size_t>(dims_[a]);
    }
    head_.assign(cells, -1);
    for (int a = 0; a < 3; ++a) inverse_cell_[a] = static_cast<double>(dims_[a]) / extent[a];
    next_.reserve(spheres);
  }

  /// Calls visit(j) for every stored sphere j in the cells around x (all within one cell
  /// size of x, at least) until a visit returns false; whether none did.
  template <typename Visit>
  bool visit_near(const Vec3& x, Visit&& visit) const {
    const std::array<std::int64_t, 3> c = cell_of(x);
    std::array<std::int64_t, 3> lo{}, hi{};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::max<std::int64_t>(0, c[a] - 1);
      hi[a] = std::min<std::int64_t>(dims_[a] - 1, c[a] + 1);
    }
    for (std::int64_t i = lo[0]; i <= hi[0]; ++i) {
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j) {
        for (std::int64_t k = lo[2]; k <= hi[2]; ++k) {
          for (std::int32_t s = head_[index(i, j, k)]; s >= 0; s = next_[s]) {
            if (!visit(s)) return false;
          }
        }
      }
    }
    return true;
  }

  /// Stores sphere `s` (numbered 0, 1, … in insertion order) at x.
  void insert(std::int32_t s, const Vec3& x) {
    const std::array<std::int64_t, 3> c = cell_of(x);
    const std::size_t cell = index(c[0], c[1], c[2]);
    next_.resize(static_cast<std::size_t>(s) + 1, -1);
    next_[s] = head_[cell];
    head_[cell] = s;
  }

 private:
  std::array<std::int64_t, 3> cell_of(const Vec3& x) const {
    std::array<std::int64_t, 3> c{};
    for (int a = 0; a < 3; ++a) {
      const auto i = static_cast<std::int64_t>(std::floor((x[a] - low_[a]) * inverse_cell_[a]));
      c[a] = std::clamp<std::int64_t>(i, 0, dims_[a] - 1);
    }
    return c;
  }

  std::size_t index(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return static_cast<std::size_t>((i * dims_[1] + j) * dims_[2] + k);
  }

  Vec3 low_;
  std::array<std::int64_t, 3> dims_{};
  std::array<double, 3> inverse_cell_{};
  std::vector<std::int32_t> head_;
  std::vector<std::int32_t> next_;
};

}  // namespace hotbed::particles
