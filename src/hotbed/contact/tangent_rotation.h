#pragma once
// Step 1 of every tangential sub-model with history (PHYSICS.md §2): the stored tangential
// vector (a displacement [m] or an elastic force [N]) is rotated into the current tangent plane
// of the contact normal n, keeping its length, because the normal turns as the spheres roll.

#include <cmath>

#include "hotbed/core/vec3.h"

namespace hotbed::contact {

/// Projects `stored` onto the plane normal to the unit vector n and restores its length
/// (V: Vec3, or contact::PlainVec3 in batched loops).
template <typename V>
[[gnu::always_inline]] inline void rotate_into_tangent_plane(const V& n, V& stored) {
  // Factor √(l²/p²) = (1 − x)^(−½), x = (s·n)²/l². The normal turns little in one step, so x is
  // tiny and the series 1 + x/2 + 3x²/8 is exact to round-off below x = 1e-5.
  const double length2 = stored.squaredNorm();
  if (length2 > 0.0) {
    const double along_n = stored.dot(n);
    stored -= along_n * n;
    const double x = along_n * along_n / length2;
    if (x < 1e-5) {
      stored *= 1.0 + x * (0.5 + 0.375 * x);
    } else {
      const double projected2 = stored.squaredNorm();
      if (projected2 > 0.0) stored *= std::sqrt(length2 / projected2);
    }
  }
}

}  // namespace hotbed::contact
