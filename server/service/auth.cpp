#include "server/service/auth.h"

#include <set>

#include "hotbed/core/file_text.h"
#include "hotbed/core/sha256.h"

namespace hotbed::server {
namespace {

std::string_view trim(std::string_view s) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

std::string digest_of(std::string_view token) {
  Sha256 sha;
  sha.update(token);
  return sha.hex();
}

}  // namespace

bool constant_time_equal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  unsigned char differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differ |= static_cast<unsigned char>(a[i] ^ b[i]);
  return differ == 0;
}

Authenticator Authenticator::local() { return Authenticator{}; }

Result<Authenticator> Authenticator::from_file(const std::filesystem::path& file) {
  const auto text = read_file_text(file);
  if (!text) return Error{"cannot read the tokens file " + file.string()};
  return from_text(*text, file.string());
}

Result<Authenticator> Authenticator::from_text(std::string_view text, const std::string& source) {
  Authenticator auth;
  auth.requires_tokens_ = true;
  std::vector<FieldError> errors;
  std::set<std::string> digests;
  int line_number = 0;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    ++line_number;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) {
      line = line.substr(0, hash);
    }
    line = trim(line);
    if (line.empty()) continue;
    const std::size_t gap = line.find_first_of(" \t");
    const std::string field = source + ":" + std::to_string(line_number);
    if (gap == std::string_view::npos) {
      errors.push_back({field, "must be `token identity [read-only]`, got one word"});
      continue;
    }
    const std::string_view token = line.substr(0, gap);
    std::string_view identity = trim(line.substr(gap));
    bool read_only = false;
    if (const std::size_t next = identity.find_first_of(" \t"); next != std::string_view::npos) {
      const std::string_view role = trim(identity.substr(next));
      identity = identity.substr(0, next);
      if (role != "read-only") {
        errors.push_back({field, "must be `token identity [read-only]`, got role \"" +
                                     std::string(role.substr(0, 64)) + "\""});
        continue;
      }
      read_only = true;
    }
    std::string digest = digest_of(token);
    if (!digests.insert(digest).second) {
      errors.push_back({field, "repeats a token of an earlier line"});
      continue;
    }
    auth.holders_.push_back(Holder{std::move(digest), std::string(identity), read_only});
  }
  if (!errors.empty()) return Error{"malformed tokens file " + source, std::move(errors)};
  if (auth.holders_.empty()) return Error{"the tokens file " + source + " holds no token"};
  return auth;
}

const Authenticator::Holder* Authenticator::find(
    std::optional<std::string_view> authorization) const {
  if (!authorization) return nullptr;
  constexpr std::string_view kBearer = "Bearer ";
  std::string_view value = trim(*authorization);
  if (value.size() <= kBearer.size() || value.substr(0, kBearer.size()) != kBearer) {
    return nullptr;
  }
  const std::string digest = digest_of(trim(value.substr(kBearer.size())));
  // Every holder is compared, the match or not, so the time does not tell which one matched.
  const Holder* match = nullptr;
  for (const Holder& holder : holders_)
    if (constant_time_equal(holder.token_digest, digest)) match = &holder;
  return match;
}

std::optional<std::string> Authenticator::identify(
    std::optional<std::string_view> authorization) const {
  if (!requires_tokens_) return std::string(kLocalIdentity);
  const Holder* holder = find(authorization);
  if (!holder) return std::nullopt;
  return holder->identity;
}

bool Authenticator::may_write(std::optional<std::string_view> authorization) const {
  if (!requires_tokens_) return true;
  const Holder* holder = find(authorization);
  return holder && !holder->read_only;
}

bool is_loopback_address(std::string_view address) {
  if (address.starts_with("unix:") || address.starts_with("unix-abstract:")) return true;
  if (address.starts_with("ipv4:")) address.remove_prefix(5);
  if (address.starts_with("ipv6:")) address.remove_prefix(5);
  std::string_view host = address;
  if (host.starts_with("[")) {
    const std::size_t close = host.find(']');
    if (close == std::string_view::npos) return false;
    host = host.substr(1, close - 1);
    return host == "::1";
  }
  if (const std::size_t colon = host.rfind(':'); colon != std::string_view::npos) {
    host = host.substr(0, colon);
  }
  if (host == "localhost") return true;
  if (!host.starts_with("127.")) return false;
  // 127.a.b.c with numeric parts only.
  int dots = 0;
  for (const char c : host) {
    if (c == '.') {
      ++dots;
    } else if (c < '0' || c > '9') {
      return false;
    }
  }
  return dots == 3;
}

}  // namespace hotbed::server
