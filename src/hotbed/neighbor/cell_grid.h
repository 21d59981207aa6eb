#pragma once
// Uniform cell grid over an axis-aligned box for neighbour searches. Particles outside the
// box are clamped into the boundary cells: the mapping stays monotone, so two spheres closer
// than one cell size always land in the same or adjacent cells and no pair is missed.

#include <cstdint>
#include <span>
#include <vector>

#include "hotbed/core/vec3.h"

namespace hotbed::neighbor {

class CellGrid {
 public:
  /// Grid over [lo, hi] with cells no smaller than min_cell_size [m] along each axis.
  CellGrid(const Vec3& lo, const Vec3& hi, double min_cell_size);

  /// Sorts the particles into cells (counting sort; within a cell by ascending index).
  void bin(std::span<const Vec3> positions);

  int cell_of(const Vec3& x) const;
  int cells_x() const { return dims_[0]; }
  int cells_y() const { return dims_[1]; }
  int cells_z() const { return dims_[2]; }
  /// Integer coordinates of a cell index.
  void coordinates(int cell, int& ix, int& iy, int& iz) const;
  int index(int ix, int iy, int iz) const { return (iz * dims_[1] + iy) * dims_[0] + ix; }

  /// Particles in a cell, ascending.
  std::span<const int> particles_in(int cell) const {
    return {sorted_.data() + cell_begin_[cell], sorted_.data() + cell_begin_[cell + 1]};
  }
  /// Cell of particle i after the last bin().
  int particle_cell(int i) const { return particle_cell_[i]; }

 private:
  Vec3 lo_;
  Vec3 inv_size_;
  int dims_[3];
  std::vector<int> cell_begin_;
  std::vector<int> sorted_;
  std::vector<int> particle_cell_;
};

}  // namespace hotbed::neighbor
