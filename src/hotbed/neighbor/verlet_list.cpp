#include "hotbed/neighbor/verlet_list.h"

#include <algorithm>

#include "hotbed/neighbor/cell_grid.h"

namespace hotbed::neighbor {

namespace {

// Calls emit(j) for every listed neighbour j > i, in the fixed cell-then-index order.
template <typename Emit>
void for_each_neighbor(const CellGrid& grid, std::span<const Vec3> x, std::span<const double> r,
                       double skin, int i, Emit&& emit) {
  int cx, cy, cz;
  grid.coordinates(grid.particle_cell(i), cx, cy, cz);
  const Vec3 xi = x[i];
  const double ri = r[i] + skin;
  for (int iz = std::max(cz - 1, 0); iz <= std::min(cz + 1, grid.cells_z() - 1); ++iz)
    for (int iy = std::max(cy - 1, 0); iy <= std::min(cy + 1, grid.cells_y() - 1); ++iy)
      for (int ix = std::max(cx - 1, 0); ix <= std::min(cx + 1, grid.cells_x() - 1); ++ix)
        for (int j : grid.particles_in(grid.index(ix, iy, iz))) {
          if (j <= i) continue;
          const double cut = ri + r[j];
          if ((x[j] - xi).squaredNorm() < cut * cut) emit(j);
        }
}

}  // namespace

void VerletList::build(std::span<const Vec3> positions, std::span<const double> radii) {
  const int n = static_cast<int>(positions.size());
  double r_max = 0.0;
  for (double r : radii) r_max = std::max(r_max, r);
  CellGrid grid(lo_, hi_, std::max(2.0 * r_max + skin_, 1e-12));
  grid.bin(positions);

  // Two passes (count, then fill) so every thread writes its own slice of one flat list.
  offsets_.assign(n + 1, 0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    std::int64_t count = 0;
    for_each_neighbor(grid, positions, radii, skin_, i, [&](int) { ++count; });
    offsets_[i + 1] = count;
  }
  for (int i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
  neighbors_.resize(offsets_[n]);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    std::int64_t k = offsets_[i];
    for_each_neighbor(grid, positions, radii, skin_, i, [&](int j) { neighbors_[k++] = j; });
  }
  x_build_.assign(positions);
  ++builds_;
}

bool VerletList::needs_rebuild(const Vec3Column& positions) const {
  if (x_build_.size() != positions.size()) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  const int n = static_cast<int>(positions.size());
  bool moved = false;
#pragma omp parallel for schedule(static) reduction(|| : moved)
  for (int i = 0; i < n; ++i) moved = moved || (positions[i] - x_build_[i]).squaredNorm() > limit2;
  return moved;
}

std::vector<std::pair<int, int>> brute_force_pairs(std::span<const Vec3> positions,
                                                   std::span<const double> radii, double skin) {
  std::vector<std::pair<int, int>> pairs;
  const int n = static_cast<int>(positions.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double cut = radii[i] + radii[j] + skin;
      if ((positions[j] - positions[i]).squaredNorm() < cut * cut) pairs.emplace_back(i, j);
    }
  return pairs;
}

}  // namespace hotbed::neighbor
