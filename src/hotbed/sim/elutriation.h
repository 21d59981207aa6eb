#pragma once
// Spheres that leave through the open top (PHYSICS.md §2: the bed has no lid). The gas grid
// ends at the outlet z = height, so a sphere above it is no longer in the bed: it feels no gas
// and deposits no volume (coupling/voidage_deposition.h), and at the next rebuild of the
// neighbour list it is taken out of the run, its mass, temperature and time kept in the
// state's elutriation record.
//
//   a free sphere leaves when its centre z_i > height;
//   an agglomerate leaves as a whole when its centre of mass z_c > height.
//
// Removing spheres changes the indices of the others: the returned map says where each old
// index went (−1 for a sphere that left), for the caller to renumber what it keeps beside the
// store (the neighbour list's contact history).

#include <cstdint>
#include <vector>

#include "hotbed/core/open_top.h"
#include "hotbed/sim/simulation_state.h"

namespace hotbed::sim {

/// Takes the spheres above `outlet` [m] out of `s`: particles, bodies, per-sphere wall
/// history, body members; appends their records to s.elutriated. Returns new_of_old (one entry
/// per old index, −1 for a removed sphere), or an empty vector when no sphere left.
std::vector<std::int32_t> remove_elutriated(SimulationState& s, double outlet);

/// Total mass of the elutriated spheres [kg].
double elutriated_mass(const SimulationState& s);

}  // namespace hotbed::sim
