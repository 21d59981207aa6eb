#pragma once
// LAMMPS data files of `atom_style sphere` (shared/bench/fill.data and packed.data).
//
// Layout (LAMMPS read_data): a title line; a header with `N atoms`, `M atom types` and the box
// (`xlo xhi`, `ylo yhi`, `zlo zhi`; other counts are ignored, a tilted box is refused); then
// sections. `Atoms # sphere` (or `# granular`, the LIGGGHTS name) holds one line per atom
// `id type diameter density x y z`, optionally followed by the image flags `ix iy iz`, which
// are applied (x += ix (xhi − xlo)). `Velocities` holds `id vx vy vz wx wy wz` for every atom.
// Other sections (Masses, Pair Coeffs, …) are skipped; `#` starts a comment. Ids may come in
// any order and particles are returned by ascending id. Units as in the file: SI here
// (diameter and positions [m], density [kg/m³], velocities [m/s], angular velocities [rad/s]).

#include <iosfwd>
#include <string>

#include "hotbed/core/error.h"
#include "hotbed/particles/particle_file.h"

namespace hotbed::particles {

/// Reads a LAMMPS `atom_style sphere` data file from `in`; `source` (the path) names it in
/// errors, which also give the line number and the bad value.
Result<ParticleFile> read_lammps_data(std::istream& in, const std::string& source);

}  // namespace hotbed::particles
