#include "hotbed/neighbor/cell_grid.h"

#include <algorithm>
#include <cmath>

namespace hotbed::neighbor {

CellGrid::CellGrid(const Vec3& lo, const Vec3& hi, double min_cell_size) : lo_(lo) {
  for (int a = 0; a < 3; ++a) {
    const double extent = std::max(hi[a] - lo[a], min_cell_size);
    dims_[a] = std::max(1, static_cast<int>(std::floor(extent / min_cell_size)));
    inv_size_[a] = dims_[a] / extent;
  }
  cell_begin_.assign(static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2] + 1, 0);
}

int CellGrid::cell_of(const Vec3& x) const {
  int c[3];
  for (int a = 0; a < 3; ++a) {
    const double f = (x[a] - lo_[a]) * inv_size_[a];
    // Compare in floating point first: a far-away (or NaN) position must not overflow the int.
    c[a] = !(f > 0.0) ? 0 : (f >= dims_[a] - 1 ? dims_[a] - 1 : static_cast<int>(f));
  }
  return index(c[0], c[1], c[2]);
}

void CellGrid::coordinates(int cell, int& ix, int& iy, int& iz) const {
  ix = cell % dims_[0];
  iy = (cell / dims_[0]) % dims_[1];
  iz = cell / (dims_[0] * dims_[1]);
}

void CellGrid::bin(std::span<const Vec3> positions) {
  const int n = static_cast<int>(positions.size());
  particle_cell_.resize(n);
  std::fill(cell_begin_.begin(), cell_begin_.end(), 0);
  for (int i = 0; i < n; ++i) {
    particle_cell_[i] = cell_of(positions[i]);
    ++cell_begin_[particle_cell_[i] + 1];
  }
  for (std::size_t c = 1; c < cell_begin_.size(); ++c) cell_begin_[c] += cell_begin_[c - 1];
  sorted_.resize(n);
  std::vector<int> fill(cell_begin_.begin(), cell_begin_.end() - 1);
  for (int i = 0; i < n; ++i) sorted_[fill[particle_cell_[i]]++] = i;
}

}  // namespace hotbed::neighbor
