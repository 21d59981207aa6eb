#pragma once
// Spatial ordering of the spheres: the order of the cells of a uniform grid (x fastest, then
// y, then z), ascending index inside a cell. Stored in this order, spheres that touch sit
// close in memory, and contiguous index ranges are horizontal slabs of the bed, so threads
// that own ranges rarely write to the same cache lines.

#include <cstdint>
#include <span>
#include <vector>

#include "hotbed/core/vec3.h"

namespace hotbed::neighbor {

/// old_of_new: the k-th sphere of the new order is old sphere old_of_new[k].
std::vector<std::int32_t> spatial_order(std::span<const Vec3> positions, const Vec3& lo,
                                        const Vec3& hi, double cell_size);

/// The inverse permutation: new_of_old[old_of_new[k]] = k.
std::vector<std::int32_t> invert_permutation(std::span<const std::int32_t> old_of_new);

}  // namespace hotbed::neighbor
