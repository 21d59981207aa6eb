#include "hotbed/case/particle_file_content.h"

#include <string>
#include <system_error>

#include "hotbed/core/file_text.h"
#include "hotbed/core/sha256.h"
#include "hotbed/core/utf8.h"

namespace hotbed::casefile {

Status embed_particle_file(v1::CaseSpec& spec, const std::filesystem::path& base_dir,
                           std::uintmax_t max_bytes) {
  if (!spec.particles().has_file()) return {};
  v1::ParticleFile& file = *spec.mutable_particles()->mutable_file();
  if (!file.content().empty() || file.path().empty()) return {};
  const auto refuse = [](const std::string& message) {
    return Error{"particles.file.path: " + message, {{"particles.file.path", message}}};
  };
  std::filesystem::path path(file.path());
  if (path.is_relative() && !base_dir.empty()) path = base_dir / path;
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return refuse("cannot read \"" + path.string() + "\": " + ec.message());
  if (size > max_bytes)
    return refuse("\"" + path.string() + "\" holds " + std::to_string(size) +
                  " bytes, more than a job can carry (" + std::to_string(max_bytes) +
                  " bytes; gRPC messages stop at 4 MiB)");
  const auto read = read_file_text(path);
  if (!read) return refuse("cannot read \"" + path.string() + "\"");
  const std::string& content = *read;
  if (content.empty()) return refuse("\"" + path.string() + "\" is empty");
  if (const auto bad = first_invalid_utf8(content))
    return refuse("\"" + path.string() + "\" is not UTF-8 text (byte " + std::to_string(*bad) +
                  "); particle files are CSV or LAMMPS data text");
  // The name keeps its extension, which picks the format; the folder means nothing elsewhere.
  file.set_path(path.filename().string());
  file.set_content(content);
  file.set_sha256(sha256_hex(content));
  return {};
}

}  // namespace hotbed::casefile
