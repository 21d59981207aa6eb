#include "hotbed/particles/particle_file.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hotbed/core/constants.h"
#include "hotbed/particles/lammps_data.h"
#include "hotbed/particles/particle_csv.h"
#include "hotbed/particles/text_fields.h"

namespace hotbed::particles {

namespace {

// The format by the name's extension, else by the first content line of `in`.
ParticleFileFormat format_of(const std::string& name, std::istream& in) {
  if (text::lowercase(std::filesystem::path(name).extension().string()) == ".csv")
    return ParticleFileFormat::kCsv;
  std::string line;
  while (std::getline(in, line)) {
    if (!text::is_content_line(line)) continue;
    return is_particle_csv_header(line) ? ParticleFileFormat::kCsv
                                        : ParticleFileFormat::kLammpsData;
  }
  return ParticleFileFormat::kLammpsData;
}

}  // namespace

Result<ParticleFileFormat> detect_particle_file_format(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Error{"cannot open particle file " + text::in_quotes(path), {}};
  return format_of(path, in);
}

Result<ParticleFile> parse_particle_file(const std::string& text, const std::string& name) {
  std::istringstream head(text);
  const ParticleFileFormat format = format_of(name, head);
  std::istringstream in(text);
  return format == ParticleFileFormat::kCsv ? read_particle_csv(in, name)
                                            : read_lammps_data(in, name);
}

Result<ParticleFile> read_particle_file(const std::string& path) {
  const auto format = detect_particle_file_format(path);
  if (!format.ok()) return format.error();
  std::ifstream in(path);
  if (!in) return Error{"cannot open particle file " + text::in_quotes(path), {}};
  return *format == ParticleFileFormat::kCsv ? read_particle_csv(in, path)
                                             : read_lammps_data(in, path);
}

std::vector<FileParticle> to_file_particles(const ParticleStore& store) {
  std::vector<FileParticle> out(store.size());
  for (std::size_t i = 0; i < store.size(); ++i) {
    FileParticle& p = out[i];
    const double r = store.radius[i];
    p.id = static_cast<std::int64_t>(i) + 1;
    p.position = store.position[i];
    p.velocity = store.velocity[i];
    p.angular_velocity = store.angular_velocity[i];
    p.diameter = 2.0 * r;
    if (r > 0.0) p.density = store.mass[i] / (4.0 / 3.0 * kPi * r * r * r);
    p.material = store.material[i];
    p.temperature = store.temperature[i];
  }
  return out;
}

}  // namespace hotbed::particles
