#include "hotbed/neighbor/spatial_order.h"

#include "hotbed/neighbor/cell_grid.h"

namespace hotbed::neighbor {

std::vector<std::int32_t> spatial_order(std::span<const Vec3> positions, const Vec3& lo,
                                        const Vec3& hi, double cell_size) {
  CellGrid grid(lo, hi, cell_size);
  grid.bin(positions);
  std::vector<std::int32_t> order;
  order.reserve(positions.size());
  const int cells = grid.cells_x() * grid.cells_y() * grid.cells_z();
  for (int c = 0; c < cells; ++c)
    for (int i : grid.particles_in(c)) order.push_back(i);
  return order;
}

std::vector<std::int32_t> invert_permutation(std::span<const std::int32_t> old_of_new) {
  std::vector<std::int32_t> inverse(old_of_new.size());
  for (std::size_t k = 0; k < old_of_new.size(); ++k)
    inverse[old_of_new[k]] = static_cast<std::int32_t>(k);
  return inverse;
}

}  // namespace hotbed::neighbor
