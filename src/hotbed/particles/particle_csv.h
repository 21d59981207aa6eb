#pragma once
// Particle CSV files: a header row naming the columns, then one row per particle.
//
// Columns (any order, names case-insensitive): x, y, z [m] and diameter [m] are required;
// vx, vy, vz [m/s], wx, wy, wz [rad/s], temperature [K], material (0-based index into the
// case's materials) and density [kg/m³] are optional. Unknown or repeated columns are refused.
// Every row has one number per column. Blank lines and lines starting with `#` are skipped.
// Rows come back in file order, with ids 1, 2, … .

#include <iosfwd>
#include <span>
#include <string>
#include <string_view>

#include "hotbed/core/error.h"
#include "hotbed/particles/particle_file.h"

namespace hotbed::particles {

/// Reads a particle CSV file from `in`; `source` (the path) names it in errors, which also
/// give the line number and the bad value.
Result<ParticleFile> read_particle_csv(std::istream& in, const std::string& source);

/// Whether `line` is a CSV header row naming x, y and z (used to recognise CSV by content).
bool is_particle_csv_header(std::string_view line);

/// Writes particles as CSV: x, y, z, diameter, vx, vy, vz, wx, wy, wz always, and each of
/// temperature, material, density when every particle has it (an Error when only some do).
/// Numbers are written in shortest round-trip form, so read_particle_csv() returns the same
/// values. The LAMMPS type is not written.
Status write_particle_csv(std::ostream& out, std::span<const FileParticle> particles);

/// write_particle_csv() to the file at `path` (created or replaced).
Status write_particle_csv(const std::string& path, std::span<const FileParticle> particles);

}  // namespace hotbed::particles
