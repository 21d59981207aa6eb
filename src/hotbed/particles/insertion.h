#pragma once
// The initial particles of a case, in one of the three ways of DESIGN.md §2
// (params::InsertionParams):
//
//  - random: every species' spheres placed at random, without overlap, in an axis-aligned
//    region (default, a zero box: the whole bed [0, width] × [0, thickness] × [0, height]).
//    Each centre is drawn uniformly from the region shrunk by the sphere's radius, so spheres
//    stay inside it; along an axis where the diameter equals the region's extent (the 1 mm
//    spheres of the 1 mm thick bed) the centre sits exactly in the middle. Larger diameters
//    are placed first; a sphere that finds no room within max_attempts_per_particle draws
//    is an Error naming its species and how many were placed. Overlap checks use a cell grid
//    of cells no smaller than the largest diameter. The draws come from hotbed::Rng seeded
//    from CaseParams::seed, so the same case and seed give the same particles everywhere.
//    Store order: species 0's spheres first, then species 1's, …, whatever the placement
//    order; velocities are zero and temperatures the species'.
//  - explicit: CaseParams::insertion.particles as listed.
//  - file: a CSV or LAMMPS data file (particle_file.h): its text when the case carries it
//    (insertion.file_content, as every job on a server does), else read from disk, a relative
//    path taken from `base_dir`. LAMMPS types 1, 2, … map to materials through file_type_material
//    (empty: all material 0); a CSV `material` column is used as given. Density and temperature
//    come from the file where it has them, else from the material and file_temperature.
//
// Masses and moments of inertia follow from the diameter and density (ParticleStore::add).

#include <string>

#include "hotbed/core/error.h"
#include "hotbed/params/case_params.h"
#include "hotbed/particles/particle_store.h"

namespace hotbed::particles {

/// Builds the initial particles of `params` into `store`, replacing what it held. On an Error
/// `store` is left unchanged. `base_dir` resolves a relative insertion.file (typically the
/// folder of the case file); empty: the working directory.
Status insert_particles(const params::CaseParams& params, ParticleStore& store,
                        const std::string& base_dir = {});

}  // namespace hotbed::particles
