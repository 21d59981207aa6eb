#pragma once
// The velocity-Verlet passes over the spheres (dem_stepper.h), written over the store's
// columns so that they run in SIMD lanes, and compiled once per instruction set
// (sim/isa/sphere_pass_kernel.cpp, isa.h). Free spheres only (body < 0): the members of a rigid
// agglomerate move with their body (bodies/rigid_integration.h). Per sphere, component by
// component, the same IEEE operations in the same order as the scalar loops they replace:
//
//   first half:   v += (Δt/2m) F,  x += Δt v,  ω += (Δt/2I) T; and whether the sphere moved
//                 more than skin/2 since the list was built, or rose above the outlet
//   gravity+kick: F += m g; with `kick`, v += (Δt/2m) F,  ω += (Δt/2I) T
//   kick:         v += (Δt/2m) F,  ω += (Δt/2I) T

#include "hotbed/sim/isa.h"
#include "hotbed/sim/sphere_columns.h"

namespace hotbed::sim {

/// Positions at the last list build, the skin test's squared limit (skin/2)² [m²] and the
/// outlet height [m] for the first half.
struct DriftCheck {
  const double *x, *y, *z;
  double limit2;
  double outlet;
};

struct SpherePassKernels {
  /// First half kick and drift of spheres [begin, end); true when one moved far (rebuild).
  bool (*first_half)(const SphereColumns& c, const DriftCheck& check, int begin, int end,
                     double dt);
  /// Gravity g [m/s²] into the force, and with `kick` the second half kick, of [begin, end).
  void (*gravity_and_kick)(const SphereColumns& c, const double* g, bool kick, int begin, int end,
                           double dt);
  /// The second half kick of [begin, end).
  void (*kick)(const SphereColumns& c, int begin, int end, double dt);
};

/// The kernels compiled for `isa` (the baseline ones where `isa` was not built).
SpherePassKernels sphere_pass_kernels(Isa isa);

}  // namespace hotbed::sim
