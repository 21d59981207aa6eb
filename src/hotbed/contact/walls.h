#pragma once
// The five walls of the bed (PHYSICS.md §2): side walls x = 0 and x = width,
// front and back plates y = 0 and y = thickness, the distributor plate z = 0. The top is
// open. A wall is an infinite-mass plane; a sphere touches it when its overlap
// δ = r − (distance from the centre to the plane) is positive.

#include <array>

#include "hotbed/params/case_params.h"

namespace hotbed::contact {

struct Wall {
  int axis;         ///< 0 = x, 1 = y, 2 = z
  double position;  ///< plane coordinate [m]
  double outward;   ///< +1: the wall bounds the coordinate from above; −1: from below
};

/// Index of each wall in the per-sphere wall history: x_low, x_high, y_low, y_high, bottom.
inline constexpr int kWallSlots = 5;

/// The enabled walls and, for each, its slot in the history.
struct WallSet {
  std::array<Wall, kWallSlots> walls{};
  std::array<int, kWallSlots> slot{};
  int count = 0;
};

inline WallSet make_walls(const params::GeometryParams& g) {
  WallSet set;
  const std::array<bool, kWallSlots> on{g.walls.x_low, g.walls.x_high, g.walls.y_low,
                                        g.walls.y_high, g.walls.bottom};
  const std::array<Wall, kWallSlots> all{Wall{0, 0.0, -1.0}, Wall{0, g.width, 1.0},
                                         Wall{1, 0.0, -1.0}, Wall{1, g.thickness, 1.0},
                                         Wall{2, 0.0, -1.0}};
  for (int w = 0; w < kWallSlots; ++w) {
    if (!on[w]) continue;
    set.walls[set.count] = all[w];
    set.slot[set.count] = w;
    ++set.count;
  }
  return set;
}

/// Overlap [m] of a sphere (centre coordinate c along the wall axis, radius r) with a wall.
inline double wall_overlap(const Wall& w, double c, double r) {
  return r - w.outward * (w.position - c);
}

}  // namespace hotbed::contact
