#include "hotbed/particles/insertion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numeric>
#include <sstream>
#include <utility>
#include <vector>

#include "hotbed/core/rng.h"
#include "hotbed/particles/particle_file.h"
#include "hotbed/particles/placement_check.h"
#include "hotbed/particles/sphere_cell_grid.h"

namespace hotbed::particles {
namespace {

/// Mixed into the case seed so that insertion draws its own stream, not the one another
/// part seeded with the bare case seed would draw.
constexpr std::uint64_t kInsertionStream = 0x696e73657274ULL;  // "insert"

/// Along an axis whose extent exceeds the diameter by at most this share of the diameter,
/// the centre is put in the middle (diameter equal to the bed thickness, up to rounding).
constexpr double kFitTolerance = 1e-9;

std::string format_number(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

std::string format_vec(const Vec3& v) {
  std::ostringstream s;
  s << '(' << v.x() << ", " << v.y() << ", " << v.z() << ')';
  return s.str();
}

/// An Error "field: message" naming the field; the field is the CaseParams path, not a
/// case-file path.
Error field_error(const std::string& field, const std::string& message) {
  return Error{field + ": " + message, {{field, message}}};
}

Status check_material(int material, const params::CaseParams& params, const std::string& field) {
  const auto n = static_cast<int>(params.materials.size());
  if (material < 0 || material >= n) {
    return field_error(field, "material " + std::to_string(material) +
                                  " does not exist (the case has " + std::to_string(n) +
                                  " materials)");
  }
  return {};
}

bool is_positive(double x) { return std::isfinite(x) && x > 0.0; }

bool is_finite(const Vec3& v) { return v.allFinite(); }

Status check_species(const params::CaseParams& params) {
  const auto& insertion = params.insertion;
  for (std::size_t s = 0; s < insertion.species.size(); ++s) {
    const params::SpeciesParams& sp = insertion.species[s];
    const std::string field = "insertion.species[" + std::to_string(s) + "]";
    if (sp.count < 0) {
      return field_error(field + ".count", "must be ≥ 0, got " + std::to_string(sp.count));
    }
    if (!is_positive(sp.diameter)) {
      return field_error(field + ".diameter", "must be > 0 m, got " + format_number(sp.diameter));
    }
    if (!is_positive(sp.temperature)) {
      return field_error(field + ".temperature",
                         "must be > 0 K, got " + format_number(sp.temperature));
    }
    if (auto status = check_material(sp.material, params, field + ".material"); !status.ok()) {
      return status;
    }
  }
  if (insertion.max_attempts_per_particle < 1) {
    return field_error("insertion.max_attempts_per_particle",
                       "must be ≥ 1, got " + std::to_string(insertion.max_attempts_per_particle));
  }
  return {};
}

Status insert_random(const params::CaseParams& params, ParticleStore& store) {
  if (auto status = check_species(params); !status.ok()) return status;
  const params::InsertionParams& insertion = params.insertion;
  const std::vector<params::SpeciesParams>& species = insertion.species;

  Vec3 low = insertion.region_min;
  Vec3 high = insertion.region_max;
  if (low.isZero(0.0) && high.isZero(0.0)) {
    const params::GeometryParams& g = params.geometry;
    low = Vec3::Zero();
    high = Vec3(g.width, g.thickness, g.height);
  }
  if (!is_finite(low) || !is_finite(high) || !(high.array() > low.array()).all()) {
    return field_error("insertion.region", "must have region_max > region_min on every axis, got " +
                                               format_vec(low) + " to " + format_vec(high));
  }

  // Species by decreasing diameter (ties in species order); store slots by species order.
  std::vector<std::size_t> order(species.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return species[a].diameter > species[b].diameter;
  });
  std::vector<std::size_t> first_slot(species.size(), 0);
  std::size_t total = 0;
  double max_diameter = 0.0;
  for (std::size_t s = 0; s < species.size(); ++s) {
    first_slot[s] = total;
    total += static_cast<std::size_t>(species[s].count);
    if (species[s].count > 0) max_diameter = std::max(max_diameter, species[s].diameter);
  }
  if (total > static_cast<std::size_t>(INT32_MAX)) {
    return field_error("insertion.species", "too many particles: " + std::to_string(total));
  }

  if (total == 0) {
    store = ParticleStore{};
    return {};
  }

  // Per species and axis, the range of centres: [low + r, high − r], or the middle of the
  // region where that range is empty up to rounding.
  std::vector<Vec3> centre_low(species.size(), Vec3::Zero());
  std::vector<Vec3> centre_span(species.size(), Vec3::Zero());
  for (std::size_t s = 0; s < species.size(); ++s) {
    if (species[s].count == 0) continue;
    const double d = species[s].diameter;
    for (int a = 0; a < 3; ++a) {
      const double span = (high[a] - low[a]) - d;
      if (span < -kFitTolerance * d) {
        const char axis = static_cast<char>('x' + a);
        return field_error("insertion.species[" + std::to_string(s) + "].diameter",
                           "a sphere of " + format_number(d) +
                               " m does not fit in the insertion region, which is " +
                               format_number(high[a] - low[a]) + " m along " + axis);
      }
      if (span <= kFitTolerance * d) {
        centre_low[s][a] = 0.5 * (low[a] + high[a]);
      } else {
        centre_low[s][a] = low[a] + 0.5 * d;
        centre_span[s][a] = span;
      }
    }
  }

  // Spheres in placement order (centre, radius) and the centre of each store slot.
  std::vector<Vec3> slot_centre(total, Vec3::Zero());
  std::vector<Vec3> centres;
  std::vector<double> radii;
  centres.reserve(total);
  radii.reserve(total);
  SphereCellGrid grid(low, high, max_diameter, total);
  Rng rng(params.seed ^ kInsertionStream);

  for (const std::size_t s : order) {
    const params::SpeciesParams& sp = species[s];
    const double r = 0.5 * sp.diameter;
    const Vec3& c_low = centre_low[s];
    const Vec3& c_span = centre_span[s];
    for (int placed = 0; placed < sp.count; ++placed) {
      bool found = false;
      Vec3 x;
      for (int attempt = 0; attempt < insertion.max_attempts_per_particle && !found; ++attempt) {
        for (int a = 0; a < 3; ++a) {
          const double u = rng.uniform();
          x[a] = c_span[a] > 0.0
                     ? std::clamp(c_low[a] + c_span[a] * u, c_low[a], c_low[a] + c_span[a])
                     : c_low[a];
        }
        found = grid.visit_near(x, [&](std::int32_t j) {
          const double reach = r + radii[static_cast<std::size_t>(j)];
          return (x - centres[static_cast<std::size_t>(j)]).squaredNorm() >= reach * reach;
        });
      }
      if (!found) {
        return Error{"random insertion: species[" + std::to_string(s) + "] (" +
                         std::to_string(sp.count) + " spheres of " + format_number(sp.diameter) +
                         " m): placed " + std::to_string(placed) + " of " +
                         std::to_string(sp.count) + " (" + std::to_string(centres.size()) + " of " +
                         std::to_string(total) + " in all) before " +
                         std::to_string(insertion.max_attempts_per_particle) +
                         " attempts found no room for the next one; the region " + format_vec(low) +
                         " to " + format_vec(high) + " m is too full",
                     {}};
      }
      grid.insert(static_cast<std::int32_t>(centres.size()), x);
      centres.push_back(x);
      radii.push_back(r);
      slot_centre[first_slot[s] + static_cast<std::size_t>(placed)] = x;
    }
  }

  ParticleStore built;
  for (std::size_t s = 0; s < species.size(); ++s) {
    const params::SpeciesParams& sp = species[s];
    const double density = params.materials[static_cast<std::size_t>(sp.material)].density;
    for (int k = 0; k < sp.count; ++k) {
      built.add(slot_centre[first_slot[s] + static_cast<std::size_t>(k)], Vec3::Zero(),
                Vec3::Zero(), 0.5 * sp.diameter, density, sp.temperature, sp.material);
    }
  }
  store = std::move(built);
  return {};
}

Status insert_explicit(const params::CaseParams& params, ParticleStore& store) {
  ParticleStore built;
  const auto& particles = params.insertion.particles;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const params::ExplicitParticle& p = particles[i];
    const std::string field = "insertion.particles[" + std::to_string(i) + "]";
    if (!is_positive(p.diameter)) {
      return field_error(field + ".diameter", "must be > 0 m, got " + format_number(p.diameter));
    }
    if (!is_positive(p.temperature)) {
      return field_error(field + ".temperature",
                         "must be > 0 K, got " + format_number(p.temperature));
    }
    if (!is_finite(p.position) || !is_finite(p.velocity) || !is_finite(p.angular_velocity)) {
      return field_error(field, "position, velocity and angular velocity must be finite");
    }
    if (auto status = check_material(p.material, params, field + ".material"); !status.ok()) {
      return status;
    }
    const double density = params.materials[static_cast<std::size_t>(p.material)].density;
    built.add(p.position, p.velocity, p.angular_velocity, 0.5 * p.diameter, density, p.temperature,
              p.material);
  }
  const auto name = [](std::size_t i) {
    const std::string field = "particles.explicit_particles[" + std::to_string(i) + "]";
    return FieldError{field, field};
  };
  if (Status s = check_placement(built, params.geometry, name); !s.ok()) return s;
  store = std::move(built);
  return {};
}

Status insert_from_file(const params::CaseParams& params, ParticleStore& store,
                        const std::string& base_dir) {
  const params::InsertionParams& insertion = params.insertion;
  if (insertion.file.empty()) return field_error("insertion.file", "must name a particle file");
  std::filesystem::path path(insertion.file);
  const bool carried = !insertion.file_content.empty();  // the case holds the file itself
  if (path.is_relative() && !base_dir.empty() && !carried)
    path = std::filesystem::path(base_dir) / path;
  const std::string source = path.string();
  const Result<ParticleFile> file =
      carried ? parse_particle_file(insertion.file_content, source) : read_particle_file(source);
  if (!file.ok()) return file.error();
  if (!is_positive(insertion.file_temperature)) {
    return field_error("insertion.file_temperature",
                       "must be > 0 K, got " + format_number(insertion.file_temperature));
  }

  ParticleStore built;
  for (const FileParticle& p : file->particles) {
    const std::string which = source + ": particle id " + std::to_string(p.id);
    int material = 0;
    if (p.material) {
      material = *p.material;
    } else if (p.type > 0 && !insertion.file_type_material.empty()) {
      const auto types = insertion.file_type_material.size();
      if (static_cast<std::size_t>(p.type) > types) {
        return field_error("insertion.file_type_material",
                           "has " + std::to_string(types) + " entries, but " + which +
                               " has atom type " + std::to_string(p.type));
      }
      material = insertion.file_type_material[static_cast<std::size_t>(p.type) - 1];
    }
    if (material < 0 || static_cast<std::size_t>(material) >= params.materials.size()) {
      return Error{which + ": material " + std::to_string(material) +
                       " does not exist (the case has " + std::to_string(params.materials.size()) +
                       " materials)",
                   {}};
    }
    const double density =
        p.density ? *p.density : params.materials[static_cast<std::size_t>(material)].density;
    const double temperature = p.temperature ? *p.temperature : insertion.file_temperature;
    built.add(p.position, p.velocity, p.angular_velocity, 0.5 * p.diameter, density, temperature,
              material);
  }
  const auto name = [&](std::size_t i) {
    const FileParticle& p = file->particles[i];
    return FieldError{"particles.file.path", source + " line " + std::to_string(p.line) +
                                                 " (particle id " + std::to_string(p.id) + ")"};
  };
  if (file->particles.empty())
    return Error{"particles.file.path: " + source + " holds no sphere",
                 {{"particles.file.path", source + " holds no sphere"}}};
  if (Status s = check_placement(built, params.geometry, name); !s.ok()) return s;
  store = std::move(built);
  return {};
}

}  // namespace

Status insert_particles(const params::CaseParams& params, ParticleStore& store,
                        const std::string& base_dir) {
  switch (params.insertion.kind) {
    case params::InsertionKind::kRandom:
      return insert_random(params, store);
    case params::InsertionKind::kExplicit:
      return insert_explicit(params, store);
    case params::InsertionKind::kFile:
      return insert_from_file(params, store, base_dir);
  }
  return field_error("insertion.kind", "unknown insertion kind");
}

}  // namespace hotbed::particles
