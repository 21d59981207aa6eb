#pragma once
// Who is calling (DESIGN.md §5, service.proto's file comment). A tokens file holds one
// `token identity [read-only]` entry per line (`#` starts a comment); a caller presents its
// token as the `authorization: Bearer <token>` metadata entry. A read-only token (for a
// dashboard) reads its identity's jobs but may not submit, cancel or delete them. A loopback
// server without a tokens file treats every caller as the one local identity, with every
// right. Tokens are kept as their SHA-256 digests and a presented token is compared with every
// one of them, in time that does not depend on how much of it matches (no early exit), so
// neither the memory nor the timing of a lookup gives a token away.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hotbed/core/error.h"

namespace hotbed::server {

/// The identity of every caller of a loopback server without tokens.
inline constexpr std::string_view kLocalIdentity = "local";

/// Maps bearer tokens to identities. Immutable once built, so safe to share between threads.
class Authenticator {
 public:
  /// Every caller is kLocalIdentity (a loopback server without a tokens file).
  static Authenticator local();

  /// Reads a tokens file; every malformed line is one FieldError naming the line number.
  static Result<Authenticator> from_file(const std::filesystem::path& file);

  /// Parses tokens-file text (the format of from_file()); `source` names it in errors.
  static Result<Authenticator> from_text(std::string_view text, const std::string& source);

  /// Whether callers must present a known token.
  bool requires_tokens() const { return requires_tokens_; }

  /// The identity for an `authorization` metadata value (absent: nullopt): kLocalIdentity
  /// without tokens; with tokens the token's identity, or nullopt when missing or unknown.
  std::optional<std::string> identify(std::optional<std::string_view> authorization) const;

  /// Whether the caller of that `authorization` may change jobs (submit, cancel, delete):
  /// false for a read-only token and for one that identify() refuses.
  bool may_write(std::optional<std::string_view> authorization) const;

  /// How many tokens are known.
  std::size_t token_count() const { return holders_.size(); }

 private:
  struct Holder {
    std::string token_digest;  ///< SHA-256 of the token, hex
    std::string identity;
    bool read_only = false;
  };
  const Holder* find(std::optional<std::string_view> authorization) const;

  bool requires_tokens_ = false;
  std::vector<Holder> holders_;
};

/// Whether two strings are equal, in time that depends on their lengths only.
bool constant_time_equal(std::string_view a, std::string_view b);

/// Whether a `HOST:PORT` listen address binds only the loopback interface: 127.0.0.0/8,
/// localhost, [::1] (also with unix: schemes). "0.0.0.0", "[::]" and any other host are not.
bool is_loopback_address(std::string_view listen_address);

}  // namespace hotbed::server
