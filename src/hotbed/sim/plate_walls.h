#pragma once
// The front and back plates (y = 0 and y = thickness) as one pass over all spheres each. In a
// bed one sphere thick nearly every sphere touches both plates, so instead of a test and a
// branch per sphere and wall, the pass evaluates the plane contact (contact_law.h
// plane_contact, the law's normal, damping and tangential sub-models) for every sphere in SIMD
// lanes and keeps the result only where the overlap δ = r − outward (y_wall − y) is positive:
//
//   touching:      f_y −= (f_s + η_n v_n) outward,  f_{z,x} += f_t,  torque += (r n) × f_t,
//                  the wall history (the two tangential components) updated
//   not touching:  force and torque unchanged, the history erased
//
// Every lane computes the same IEEE operations in the same order as the scalar plane_contact,
// so the forces and histories are bit-identical to one sphere at a time. One material against
// the walls (one coefficient set for the pass); the engine keeps the scalar walls otherwise.
// Compiled once per instruction set (sim/isa/plate_wall_kernel.cpp, isa.h).

#include <cstdint>

#include "hotbed/contact/law_registry.h"
#include "hotbed/contact/pair_coefficients.h"
#include "hotbed/contact/walls.h"
#include "hotbed/sim/isa.h"
#include "hotbed/sim/sphere_columns.h"

namespace hotbed::sim {

/// The spheres [begin, end) a plate pass reads and updates: the store's columns, the damping
/// constant against the wall per sphere, and the plate's history (contact/wall_history.h).
struct PlateSpheres {
  SphereColumns c;
  const double* damping = nullptr;  ///< Law::Damping::pair_constant against the wall, per sphere
  double *shear_x = nullptr, *shear_y = nullptr, *shear_z = nullptr;  ///< [m] (or [N])
  std::uint8_t* touching = nullptr;                                   ///< 1 while touching
  int begin = 0, end = 0;
};

/// Adds the contacts of spheres [s.begin, s.end) with the plate `wall` (axis 1) under the law
/// with coefficients `c`; DEM step dt [s].
using PlateWallKernel = void (*)(const contact::LawChoice& law, const contact::PairCoefficients& c,
                                 const contact::Wall& wall, const PlateSpheres& s, double dt);

/// The kernel compiled for `isa` (the baseline one where `isa` was not built).
PlateWallKernel plate_wall_kernel(Isa isa);

}  // namespace hotbed::sim
