#include "server/dashboard/browser_sessions.h"

#include "hotbed/core/random_token.h"

namespace hotbed::server {

std::string BrowserSessions::open(const Viewer& viewer) {
  const std::string id = random_hex_token();
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard lock(mutex_);
  drop_expired(now);
  sessions_[id] = Session{viewer, now + kLifetime};
  return id;
}

std::optional<Viewer> BrowserSessions::find(const std::string& session_id) {
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard lock(mutex_);
  auto it = sessions_.find(session_id);
  if (it == sessions_.end()) return std::nullopt;
  if (it->second.expires <= now) {
    sessions_.erase(it);
    return std::nullopt;
  }
  it->second.expires = now + kLifetime;
  return it->second.viewer;
}

void BrowserSessions::close(const std::string& session_id) {
  std::lock_guard lock(mutex_);
  sessions_.erase(session_id);
}

std::size_t BrowserSessions::size() {
  std::lock_guard lock(mutex_);
  drop_expired(std::chrono::steady_clock::now());
  return sessions_.size();
}

void BrowserSessions::drop_expired(std::chrono::steady_clock::time_point now) {
  for (auto it = sessions_.begin(); it != sessions_.end();)
    it = it->second.expires <= now ? sessions_.erase(it) : std::next(it);
}

std::string cookie_value(const std::string& header, const std::string& name) {
  std::size_t pos = 0;
  while (pos < header.size()) {
    while (pos < header.size() && (header[pos] == ' ' || header[pos] == ';')) ++pos;
    const std::size_t end = std::min(header.find(';', pos), header.size());
    const std::string pair = header.substr(pos, end - pos);
    const std::size_t eq = pair.find('=');
    if (eq != std::string::npos && pair.substr(0, eq) == name) return pair.substr(eq + 1);
    pos = end + 1;
  }
  return {};
}

}  // namespace hotbed::server
