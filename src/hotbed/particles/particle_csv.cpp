#include "hotbed/particles/particle_csv.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <fstream>
#include <istream>
#include <ostream>
#include <system_error>
#include <utility>
#include <vector>

#include "hotbed/particles/text_fields.h"

namespace hotbed::particles {
namespace {

using text::in_quotes;
using text::is_content_line;
using text::line_error;
using text::lowercase;
using text::parse_double;
using text::parse_integer;
using text::read_lines;
using text::split_commas;
using text::strip_quotes;
using text::trim;

enum class Column {
  kX,
  kY,
  kZ,
  kDiameter,
  kVx,
  kVy,
  kVz,
  kWx,
  kWy,
  kWz,
  kTemperature,
  kMaterial,
  kDensity
};

constexpr std::array<std::string_view, 13> kColumnNames = {
    "x",  "y",  "z",  "diameter",    "vx",       "vy",     "vz",
    "wx", "wy", "wz", "temperature", "material", "density"};

std::string known_columns() {
  std::string s;
  for (const auto name : kColumnNames) {
    if (!s.empty()) s += ", ";
    s += name;
  }
  return s;
}

Status store_csv_value(Column column, std::string_view token, FileParticle& p,
                       const std::string& source, std::size_t line) {
  const std::string name(kColumnNames[static_cast<std::size_t>(column)]);
  if (column == Column::kMaterial) {
    const auto value = parse_integer(token);
    if (!value || *value < 0 || *value > 1'000'000) {
      return line_error(source, line,
                        "material: expected a non-negative integer, got " + in_quotes(token));
    }
    p.material = static_cast<int>(*value);
    return {};
  }
  const auto value = parse_double(token);
  const bool positive =
      column == Column::kDiameter || column == Column::kTemperature || column == Column::kDensity;
  if (!value || (positive && !(*value > 0.0))) {
    return line_error(source, line,
                      name + ": expected " + (positive ? "a positive number" : "a number") +
                          ", got " + in_quotes(token));
  }
  switch (column) {
    case Column::kX:
      p.position.x() = *value;
      break;
    case Column::kY:
      p.position.y() = *value;
      break;
    case Column::kZ:
      p.position.z() = *value;
      break;
    case Column::kDiameter:
      p.diameter = *value;
      break;
    case Column::kVx:
      p.velocity.x() = *value;
      break;
    case Column::kVy:
      p.velocity.y() = *value;
      break;
    case Column::kVz:
      p.velocity.z() = *value;
      break;
    case Column::kWx:
      p.angular_velocity.x() = *value;
      break;
    case Column::kWy:
      p.angular_velocity.y() = *value;
      break;
    case Column::kWz:
      p.angular_velocity.z() = *value;
      break;
    case Column::kTemperature:
      p.temperature = *value;
      break;
    case Column::kDensity:
      p.density = *value;
      break;
    case Column::kMaterial:
      break;
  }
  return {};
}

void append_number(std::string& out, double value) {
  std::array<char, 32> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), ec == std::errc() ? end : buffer.data());
}

/// Whether every particle has `field`; an Error naming the first one without when only some do.
template <typename Has>
Result<bool> column_present(std::span<const FileParticle> particles, const char* name, Has has) {
  const auto count = std::count_if(particles.begin(), particles.end(), has);
  if (count == 0) return false;
  if (static_cast<std::size_t>(count) == particles.size()) return true;
  const auto missing = std::find_if_not(particles.begin(), particles.end(), has);
  return Error{"particle CSV: particle " + std::to_string(missing - particles.begin()) + " (id " +
                   std::to_string(missing->id) + ") has no " + name + " while others have one",
               {}};
}

}  // namespace

Result<ParticleFile> read_particle_csv(std::istream& in, const std::string& source) {
  const std::vector<std::string> lines = read_lines(in);
  std::size_t i = 0;
  while (i < lines.size() && !is_content_line(lines[i])) ++i;
  if (i == lines.size())
    return Error{source + ": no header row (expected columns x,y,z,diameter)", {}};

  const std::size_t header_line = i + 1;
  std::vector<Column> columns;
  std::array<bool, kColumnNames.size()> seen{};
  for (const auto field : split_commas(lines[i])) {
    const std::string name = lowercase(strip_quotes(field));
    const auto it = std::find(kColumnNames.begin(), kColumnNames.end(), name);
    if (it == kColumnNames.end()) {
      return line_error(source, header_line,
                        "unknown column " + in_quotes(field) + " (known: " + known_columns() + ")");
    }
    const auto index = static_cast<std::size_t>(it - kColumnNames.begin());
    if (seen[index])
      return line_error(source, header_line, "column " + in_quotes(field) + " repeats");
    seen[index] = true;
    columns.push_back(static_cast<Column>(index));
  }
  for (const Column required : {Column::kX, Column::kY, Column::kZ, Column::kDiameter}) {
    if (!seen[static_cast<std::size_t>(required)]) {
      return line_error(source, header_line,
                        "missing column " +
                            in_quotes(kColumnNames[static_cast<std::size_t>(required)]) +
                            " (x, y, z and diameter are required)");
    }
  }

  ParticleFile file;
  file.format = ParticleFileFormat::kCsv;
  for (const Column c : columns) {
    if (c >= Column::kVx && c <= Column::kWz) file.has_velocities = true;
  }
  for (++i; i < lines.size(); ++i) {
    if (!is_content_line(lines[i])) continue;
    const std::size_t line = i + 1;
    const auto fields = split_commas(lines[i]);
    if (fields.size() != columns.size()) {
      return line_error(source, line,
                        "expected " + std::to_string(columns.size()) + " fields, got " +
                            std::to_string(fields.size()) + " in " + in_quotes(trim(lines[i])));
    }
    FileParticle p;
    p.id = static_cast<std::int64_t>(file.particles.size()) + 1;
    p.line = line;
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (auto status = store_csv_value(columns[k], fields[k], p, source, line); !status.ok()) {
        return status.error();
      }
    }
    file.particles.push_back(std::move(p));
  }
  return file;
}

bool is_particle_csv_header(std::string_view line) {
  int coordinates = 0;
  for (const auto field : split_commas(line)) {
    const std::string name = lowercase(strip_quotes(field));
    if (name == "x" || name == "y" || name == "z") ++coordinates;
  }
  return coordinates == 3;
}

Status write_particle_csv(std::ostream& out, std::span<const FileParticle> particles) {
  const auto has_temperature = column_present(
      particles, "temperature", [](const FileParticle& p) { return p.temperature.has_value(); });
  if (!has_temperature.ok()) return has_temperature.error();
  const auto has_material = column_present(
      particles, "material", [](const FileParticle& p) { return p.material.has_value(); });
  if (!has_material.ok()) return has_material.error();
  const auto has_density = column_present(
      particles, "density", [](const FileParticle& p) { return p.density.has_value(); });
  if (!has_density.ok()) return has_density.error();

  std::string text = "x,y,z,diameter,vx,vy,vz,wx,wy,wz";
  if (*has_temperature) text += ",temperature";
  if (*has_material) text += ",material";
  if (*has_density) text += ",density";
  text += '\n';
  for (const FileParticle& p : particles) {
    const std::array<double, 10> values = {
        p.position.x(),         p.position.y(),        p.position.z(), p.diameter,
        p.velocity.x(),         p.velocity.y(),        p.velocity.z(), p.angular_velocity.x(),
        p.angular_velocity.y(), p.angular_velocity.z()};
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (k > 0) text += ',';
      append_number(text, values[k]);
    }
    if (*has_temperature) {
      text += ',';
      append_number(text, *p.temperature);
    }
    if (*has_material) text += ',' + std::to_string(*p.material);
    if (*has_density) {
      text += ',';
      append_number(text, *p.density);
    }
    text += '\n';
  }
  out << text;
  if (!out) return Error{"particle CSV: write failed", {}};
  return {};
}

Status write_particle_csv(const std::string& path, std::span<const FileParticle> particles) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) return Error{"cannot create particle file " + in_quotes(path), {}};
  if (auto status = write_particle_csv(out, particles); !status.ok()) {
    return Error{path + ": " + status.error().message, {}};
  }
  out.close();
  if (!out) return Error{"cannot write particle file " + in_quotes(path), {}};
  return {};
}

}  // namespace hotbed::particles
