#pragma once
// Where the spheres of an explicit list or a particle file may start (PHYSICS.md §1): in the
// bed, clear of its walls and of each other. For sphere i (radius r_i, diameter d_i, centre x_i):
//
//   the centre lies in the bed:  0 ≤ x ≤ width,  0 ≤ y ≤ thickness,  0 ≤ z < height
//     (above the outlet it would have left already: sim/elutriation.h)
//   it fits between the front and back plates, when both exist:  d_i ≤ thickness (1 + tol)
//   overlap with each wall that exists:  r_i − (distance to the plane) ≤ tol d_i
//   overlap of two spheres:  r_i + r_j − |x_i − x_j| ≤ tol min(d_i, d_j)
//   the list holds at least one sphere
//
// tol = kPlacementOverlapTolerance = 1 % of the diameter. A settled bed exported from a run
// overlaps far less (the linear law's kn δ = m g gives δ ≈ 6e-9 m for a 1 mm sphere); an
// overlap of a few per cent already starts the spheres with a repulsion of several times
// their weight, and a sphere through the distributor is shot away by the plate's spring.

#include <cstddef>
#include <functional>
#include <string>

#include "hotbed/core/error.h"
#include "hotbed/params/case_params.h"
#include "hotbed/particles/particle_store.h"

namespace hotbed::particles {

inline constexpr double kPlacementOverlapTolerance = 0.01;  ///< share of the diameter [-]

/// Names sphere i of the store for an error: the case field at fault and, as the message,
/// where the sphere came from (e.g. {"particles.explicit_particles[3]", the same} or
/// {"particles.file.path", "bed.csv line 7 (particle id 6)"}).
using SphereNamer = std::function<FieldError(std::size_t i)>;

/// Checks the spheres of `store` against the rules above for the bed `g`; the first problem
/// found is an Error whose message and field come from `name`.
Status check_placement(const ParticleStore& store, const params::GeometryParams& g,
                       const SphereNamer& name);

}  // namespace hotbed::particles
