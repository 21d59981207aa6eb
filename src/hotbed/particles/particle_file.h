#pragma once
// Particle files: the start state of a case read from disk (DESIGN.md §2), either a LAMMPS
// `atom_style sphere` data file (lammps_data.h) or a CSV file with named columns
// (particle_csv.h). The readers only report what a file holds, in SI units (positions and
// diameters [m], velocities [m/s], angular velocities [rad/s], density [kg/m³], temperature
// [K]); the caller maps LAMMPS types to materials and fills in defaults (insertion.h).
// Every read error names the file, the line number and the offending value.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/core/vec3.h"
#include "hotbed/particles/particle_store.h"

namespace hotbed::particles {

/// One particle as a file describes it.
struct FileParticle {
  std::int64_t id = 0;                   ///< LAMMPS atom id; CSV: 1-based row number
  Vec3 position = Vec3::Zero();          ///< [m]
  Vec3 velocity = Vec3::Zero();          ///< [m/s]; zero when the file has none
  Vec3 angular_velocity = Vec3::Zero();  ///< [rad/s]; zero when the file has none
  double diameter = 0.0;                 ///< [m]
  std::optional<double> density;         ///< [kg/m³] when the file gives it
  int type = 0;                          ///< LAMMPS atom type (1-based); 0 for CSV
  std::optional<int> material;           ///< CSV `material` column (0-based index)
  std::optional<double> temperature;     ///< [K] when the file gives it
  std::size_t line = 0;                  ///< the file line that describes it (1-based)
};

enum class ParticleFileFormat { kLammpsData, kCsv };

/// The contents of one particle file.
struct ParticleFile {
  ParticleFileFormat format = ParticleFileFormat::kCsv;
  std::vector<FileParticle> particles;
  bool has_velocities = false;   ///< LAMMPS: a Velocities section; CSV: any v/w column
  int atom_types = 0;            ///< LAMMPS `atom types` header; 0 for CSV
  std::optional<Vec3> box_low;   ///< LAMMPS box (xlo, ylo, zlo) [m]
  std::optional<Vec3> box_high;  ///< LAMMPS box (xhi, yhi, zhi) [m]
};

/// Which format `path` holds: a `.csv` extension, or else a first content line whose
/// comma-separated fields include x, y and z, means CSV; anything else is read as LAMMPS data.
Result<ParticleFileFormat> detect_particle_file_format(const std::string& path);

/// Reads the particle file at `path` in the format detect_particle_file_format() finds.
Result<ParticleFile> read_particle_file(const std::string& path);

/// Reads a particle file from its text, `name` standing for its path (the format as above,
/// from name and text; errors name it).
Result<ParticleFile> parse_particle_file(const std::string& text, const std::string& name);

/// The store as file particles (ids 1…n in store order; density from mass and radius), e.g.
/// to export a settled bed as a CSV start state.
std::vector<FileParticle> to_file_particles(const ParticleStore& store);

}  // namespace hotbed::particles
