#include "hotbed/particles/lammps_data.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <istream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hotbed/particles/text_fields.h"

namespace hotbed::particles {
namespace {

using text::in_quotes;
using text::line_error;
using text::parse_double;
using text::parse_integer;
using text::read_lines;
using text::split_whitespace;
using text::trim;

enum class Section { kHeader, kAtoms, kVelocities, kSkipped };

/// Section keywords of LAMMPS data files (read_data); those other than Atoms and Velocities
/// are skipped, as is any "... Coeffs" section.
bool is_section_keyword(std::string_view name) {
  static constexpr std::array<std::string_view, 11> kNames = {
      "Atoms",  "Velocities", "Masses", "Ellipsoids", "Lines",    "Triangles",
      "Bodies", "Bonds",      "Angles", "Dihedrals",  "Impropers"};
  if (std::find(kNames.begin(), kNames.end(), name) != kNames.end()) return true;
  constexpr std::string_view kCoeffs = "Coeffs";
  return name.size() > kCoeffs.size() && name.ends_with(kCoeffs);
}

/// Whether tokens[1…] name a header count other than atoms and atom types (read_data):
/// `N bonds`, `N bond types`, `N extra bond per atom`, `N ellipsoids`, … . They do not concern
/// spheres.
bool is_other_count_keyword(const std::vector<std::string_view>& tokens) {
  static constexpr std::array<std::string_view, 5> kTopology = {"bond", "angle", "dihedral",
                                                                "improper", "special"};
  static constexpr std::array<std::string_view, 5> kBodies = {"ellipsoids", "lines", "triangles",
                                                              "bodies", "crossterms"};
  const auto is_topology = [&](std::string_view word, bool special_allowed) {
    const auto end = special_allowed ? kTopology.end() : kTopology.end() - 1;
    return std::find(kTopology.begin(), end, word) != end;
  };
  if (tokens.size() == 2) {
    const std::string_view w = tokens[1];
    if (std::find(kBodies.begin(), kBodies.end(), w) != kBodies.end()) return true;
    return w.size() > 1 && w.back() == 's' && is_topology(w.substr(0, w.size() - 1), false);
  }
  if (tokens.size() == 3) return tokens[2] == "types" && is_topology(tokens[1], false);
  return tokens.size() == 5 && tokens[1] == "extra" && is_topology(tokens[2], true) &&
         tokens[3] == "per" && tokens[4] == "atom";
}

struct AtomLine {
  FileParticle particle;
  std::array<std::int64_t, 3> image{0, 0, 0};
  std::size_t line = 0;
};

struct VelocityLine {
  std::int64_t id = 0;
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
  std::size_t line = 0;
};

/// Parses tokens[first..first+3) as a finite vector; names the first bad one in `bad`.
bool parse_vec3(const std::vector<std::string_view>& tokens, std::size_t first, Vec3& out,
                std::size_t& bad) {
  for (std::size_t k = 0; k < 3; ++k) {
    const auto value = parse_double(tokens[first + k]);
    if (!value) {
      bad = first + k;
      return false;
    }
    out[static_cast<Eigen::Index>(k)] = *value;
  }
  return true;
}

class LammpsReader {
 public:
  explicit LammpsReader(const std::string& source) : source_(source) {}

  Result<ParticleFile> read(std::istream& in) {
    const std::vector<std::string> lines = read_lines(in);
    // Line 1 is the title, whatever it holds.
    for (std::size_t i = 1; i < lines.size(); ++i) {
      if (auto status = read_line(lines[i], i + 1); !status.ok()) return status.error();
    }
    return finish();
  }

 private:
  Status read_line(std::string_view raw, std::size_t line) {
    std::string_view comment;
    if (const std::size_t hash = raw.find('#'); hash != std::string_view::npos) {
      comment = raw.substr(hash + 1);
      raw = raw.substr(0, hash);
    }
    const std::string_view content = trim(raw);
    if (content.empty()) return {};
    if (std::isalpha(static_cast<unsigned char>(content.front())) && is_section_keyword(content)) {
      return start_section(content, comment, line);
    }
    const std::vector<std::string_view> tokens = split_whitespace(content);
    switch (section_) {
      case Section::kHeader:
        return read_header(tokens, content, line);
      case Section::kAtoms:
        return read_atom(tokens, line);
      case Section::kVelocities:
        return read_velocity(tokens, line);
      case Section::kSkipped:
        return {};
    }
    return {};
  }

  Status start_section(std::string_view name, std::string_view comment, std::size_t line) {
    if (name == "Atoms") {
      if (atoms_line_ != 0) {
        return line_error(
            source_, line,
            "second Atoms section (the first is at line " + std::to_string(atoms_line_) + ")");
      }
      const auto style = split_whitespace(comment);
      if (!style.empty() && style.front() != "sphere" && style.front() != "granular") {
        return line_error(source_, line,
                          "atom style " + in_quotes(style.front()) +
                              " is not supported; expected 'Atoms # sphere'");
      }
      atoms_line_ = line;
      section_ = Section::kAtoms;
    } else if (name == "Velocities") {
      if (velocities_line_ != 0) {
        return line_error(source_, line,
                          "second Velocities section (the first is at line " +
                              std::to_string(velocities_line_) + ")");
      }
      velocities_line_ = line;
      section_ = Section::kVelocities;
    } else {
      section_ = Section::kSkipped;
    }
    return {};
  }

  Status read_header(const std::vector<std::string_view>& tokens, std::string_view content,
                     std::size_t line) {
    if (tokens.size() == 2 && tokens[1] == "atoms") {
      const auto n = parse_integer(tokens[0]);
      if (!n || *n < 0) {
        return line_error(
            source_, line,
            "atom count: expected a non-negative integer, got " + in_quotes(tokens[0]));
      }
      atom_count_ = *n;
      atom_count_line_ = line;
      return {};
    }
    if (tokens.size() == 3 && tokens[1] == "atom" && tokens[2] == "types") {
      const auto n = parse_integer(tokens[0]);
      if (!n || *n < 1 || *n > 1'000'000) {
        return line_error(source_, line,
                          "atom types: expected a positive integer, got " + in_quotes(tokens[0]));
      }
      atom_types_ = static_cast<int>(*n);
      return {};
    }
    if (tokens.size() == 4 && tokens[2].size() == 3 && tokens[3].size() == 3 &&
        tokens[2].ends_with("lo") && tokens[3].ends_with("hi") &&
        tokens[2].front() == tokens[3].front()) {
      const char axis = tokens[2].front();
      if (axis < 'x' || axis > 'z') {
        return line_error(source_, line, "unrecognised header line " + in_quotes(content));
      }
      const int k = axis - 'x';
      for (int j = 0; j < 2; ++j) {
        const auto value = parse_double(tokens[static_cast<std::size_t>(j)]);
        if (!value) {
          return line_error(source_, line,
                            std::string(tokens[2 + static_cast<std::size_t>(j)]) +
                                ": expected a number, got " +
                                in_quotes(tokens[static_cast<std::size_t>(j)]));
        }
        (j == 0 ? box_low_ : box_high_)[k] = *value;
      }
      if (!(box_high_[k] > box_low_[k])) {
        return line_error(source_, line,
                          std::string(1, axis) + "hi must exceed " + std::string(1, axis) +
                              "lo, got " + in_quotes(content));
      }
      box_seen_[static_cast<std::size_t>(k)] = true;
      return {};
    }
    if (tokens.size() == 6 && tokens[3] == "xy" && tokens[4] == "xz" && tokens[5] == "yz") {
      for (std::size_t j = 0; j < 3; ++j) {
        const auto tilt = parse_double(tokens[j]);
        if (!tilt || *tilt != 0.0) {
          return line_error(source_, line,
                            "triclinic boxes are not supported, got tilt " + in_quotes(tokens[j]));
        }
      }
      return {};
    }
    // Other counts (bonds, ellipsoids, "extra bond per atom", …) do not concern spheres.
    if (tokens.size() >= 2 && parse_integer(tokens[0]) && is_other_count_keyword(tokens)) {
      return {};
    }
    return line_error(source_, line, "unrecognised header line " + in_quotes(content));
  }

  Status read_atom(const std::vector<std::string_view>& tokens, std::size_t line) {
    if (tokens.size() != 7 && tokens.size() != 10) {
      return line_error(source_, line,
                        "expected 7 or 10 columns (id type diameter density x y z [ix iy iz]), "
                        "got " +
                            std::to_string(tokens.size()));
    }
    AtomLine atom;
    atom.line = line;
    FileParticle& p = atom.particle;
    p.line = line;
    const auto id = parse_integer(tokens[0]);
    if (!id || *id < 1) {
      return line_error(source_, line,
                        "id: expected a positive integer, got " + in_quotes(tokens[0]));
    }
    p.id = *id;
    const auto type = parse_integer(tokens[1]);
    if (!type || *type < 1 || (atom_types_ > 0 && *type > atom_types_)) {
      const std::string range = atom_types_ > 0
                                    ? "an integer in [1, " + std::to_string(atom_types_) + "]"
                                    : "a positive integer";
      return line_error(source_, line, "type: expected " + range + ", got " + in_quotes(tokens[1]));
    }
    p.type = static_cast<int>(*type);
    const auto diameter = parse_double(tokens[2]);
    if (!diameter || !(*diameter > 0.0)) {
      return line_error(source_, line,
                        "diameter: expected a positive number, got " + in_quotes(tokens[2]));
    }
    p.diameter = *diameter;
    const auto density = parse_double(tokens[3]);
    if (!density || !(*density > 0.0)) {
      return line_error(source_, line,
                        "density: expected a positive number, got " + in_quotes(tokens[3]));
    }
    p.density = *density;
    std::size_t bad = 0;
    if (!parse_vec3(tokens, 4, p.position, bad)) {
      return line_error(source_, line,
                        std::string(1, static_cast<char>('x' + (bad - 4))) +
                            ": expected a number, got " + in_quotes(tokens[bad]));
    }
    if (tokens.size() == 10) {
      for (std::size_t k = 0; k < 3; ++k) {
        const auto image = parse_integer(tokens[7 + k]);
        if (!image) {
          return line_error(source_, line,
                            std::string("i") + static_cast<char>('x' + k) +
                                ": expected an integer image flag, got " +
                                in_quotes(tokens[7 + k]));
        }
        atom.image[k] = *image;
      }
    }
    atoms_.push_back(std::move(atom));
    return {};
  }

  Status read_velocity(const std::vector<std::string_view>& tokens, std::size_t line) {
    if (tokens.size() != 7) {
      return line_error(
          source_, line,
          "expected 7 columns (id vx vy vz wx wy wz), got " + std::to_string(tokens.size()));
    }
    VelocityLine v;
    v.line = line;
    const auto id = parse_integer(tokens[0]);
    if (!id || *id < 1) {
      return line_error(source_, line,
                        "id: expected a positive integer, got " + in_quotes(tokens[0]));
    }
    v.id = *id;
    std::size_t bad = 0;
    static constexpr std::array<const char*, 6> kNames = {"vx", "vy", "vz", "wx", "wy", "wz"};
    if (!parse_vec3(tokens, 1, v.velocity, bad) ||
        !parse_vec3(tokens, 4, v.angular_velocity, bad)) {
      return line_error(
          source_, line,
          std::string(kNames[bad - 1]) + ": expected a number, got " + in_quotes(tokens[bad]));
    }
    velocities_.push_back(v);
    return {};
  }

  Result<ParticleFile> finish() {
    if (atom_count_ < 0) return Error{source_ + ": the header has no 'N atoms' line", {}};
    const auto expected = static_cast<std::size_t>(atom_count_);
    if (atoms_.size() != expected) {
      const std::size_t where = atoms_line_ != 0 ? atoms_line_ : atom_count_line_;
      return line_error(source_, where,
                        "the Atoms section has " + std::to_string(atoms_.size()) +
                            " lines but line " + std::to_string(atom_count_line_) + " says " +
                            std::to_string(atom_count_) + " atoms");
    }
    std::stable_sort(atoms_.begin(), atoms_.end(), [](const AtomLine& a, const AtomLine& b) {
      return a.particle.id < b.particle.id;
    });
    for (std::size_t i = 1; i < atoms_.size(); ++i) {
      if (atoms_[i].particle.id == atoms_[i - 1].particle.id) {
        return line_error(source_, atoms_[i].line,
                          "atom id " + std::to_string(atoms_[i].particle.id) +
                              " repeats the id of line " + std::to_string(atoms_[i - 1].line));
      }
    }
    const bool has_box = box_seen_[0] && box_seen_[1] && box_seen_[2];
    for (AtomLine& atom : atoms_) {
      for (std::size_t k = 0; k < 3; ++k) {
        if (atom.image[k] == 0) continue;
        if (!has_box) {
          return line_error(source_, atom.line, "image flags need the box in the header");
        }
        const auto e = static_cast<Eigen::Index>(k);
        atom.particle.position[e] +=
            static_cast<double>(atom.image[k]) * (box_high_[e] - box_low_[e]);
      }
    }
    if (auto status = apply_velocities(); !status.ok()) return status.error();

    ParticleFile file;
    file.format = ParticleFileFormat::kLammpsData;
    file.has_velocities = velocities_line_ != 0;
    file.atom_types = atom_types_;
    if (has_box) {
      file.box_low = box_low_;
      file.box_high = box_high_;
    }
    file.particles.reserve(atoms_.size());
    for (AtomLine& atom : atoms_) file.particles.push_back(std::move(atom.particle));
    return file;
  }

  Status apply_velocities() {
    if (velocities_line_ == 0) return {};
    if (velocities_.size() != atoms_.size()) {
      return line_error(source_, velocities_line_,
                        "the Velocities section has " + std::to_string(velocities_.size()) +
                            " lines for " + std::to_string(atoms_.size()) + " atoms");
    }
    std::vector<std::size_t> set_by(atoms_.size(), 0);
    for (const VelocityLine& v : velocities_) {
      const auto it =
          std::lower_bound(atoms_.begin(), atoms_.end(), v.id,
                           [](const AtomLine& a, std::int64_t id) { return a.particle.id < id; });
      if (it == atoms_.end() || it->particle.id != v.id) {
        return line_error(source_, v.line,
                          "velocity for atom id " + std::to_string(v.id) +
                              ", which the Atoms section does not have");
      }
      const auto index = static_cast<std::size_t>(it - atoms_.begin());
      if (set_by[index] != 0) {
        return line_error(source_, v.line,
                          "second velocity for atom id " + std::to_string(v.id) +
                              " (the first is at line " + std::to_string(set_by[index]) + ")");
      }
      set_by[index] = v.line;
      it->particle.velocity = v.velocity;
      it->particle.angular_velocity = v.angular_velocity;
    }
    return {};
  }

  const std::string& source_;
  Section section_ = Section::kHeader;
  std::int64_t atom_count_ = -1;
  std::size_t atom_count_line_ = 0;
  int atom_types_ = 0;
  Vec3 box_low_ = Vec3::Zero();
  Vec3 box_high_ = Vec3::Zero();
  std::array<bool, 3> box_seen_{false, false, false};
  std::size_t atoms_line_ = 0;
  std::size_t velocities_line_ = 0;
  std::vector<AtomLine> atoms_;
  std::vector<VelocityLine> velocities_;
};

}  // namespace

Result<ParticleFile> read_lammps_data(std::istream& in, const std::string& source) {
  return LammpsReader(source).read(in);
}

}  // namespace hotbed::particles
