#pragma once
// A case that names a particle file, made self-contained for a server: the client reads the
// file and puts its text and SHA-256 into particles.file (content, sha256), since the server
// reads no client path. A case without a file, or one that already carries it, is left as is.

#include <cstdint>
#include <filesystem>

#include "hotbed/core/error.h"
#include "hotbed/v1/case.pb.h"

namespace hotbed::casefile {

/// The largest particle file a job carries [bytes]: a submit must fit gRPC's 4 MiB message.
inline constexpr std::uintmax_t kMaxEmbeddedParticleFileBytes = 3 << 20;

/// Reads particles.file.path (a relative path from `base_dir`, the case file's folder) into
/// particles.file.content, sets sha256 and keeps only the file's name as path. Errors name the
/// field and the path: no such file, a file that is not UTF-8 text, or one larger than `max_bytes`.
Status embed_particle_file(v1::CaseSpec& spec, const std::filesystem::path& base_dir,
                           std::uintmax_t max_bytes = kMaxEmbeddedParticleFileBytes);

}  // namespace hotbed::casefile
