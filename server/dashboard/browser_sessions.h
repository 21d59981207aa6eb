#pragma once
// Browser logins to the dashboard (dashboard_server.h). A browser presents its bearer token
// once (POST /api/login); the token is checked by the Authenticator, as for gRPC, and the
// browser gets a random session id in an HttpOnly, SameSite=Strict cookie that stands for the
// token's identity and rights for kLifetime, renewed by use. Sessions live in memory: a server
// restart logs browsers out. Thread-safe.

#include <chrono>
#include <map>
#include <mutex>
#include <optional>
#include <string>

namespace hotbed::server {

/// Who a dashboard request comes from.
struct Viewer {
  std::string identity;
};

class BrowserSessions {
 public:
  static constexpr auto kLifetime = std::chrono::hours(12);
  /// The cookie's name.
  static constexpr const char* kCookie = "hotbed_session";

  /// A new session for `viewer`; returns its id (64 hex digits).
  std::string open(const Viewer& viewer);
  /// The viewer of a live session; nullopt for an unknown or expired id.
  std::optional<Viewer> find(const std::string& session_id);
  void close(const std::string& session_id);
  /// Live sessions.
  std::size_t size();

 private:
  struct Session {
    Viewer viewer;
    std::chrono::steady_clock::time_point expires;
  };
  void drop_expired(std::chrono::steady_clock::time_point now);

  std::mutex mutex_;
  std::map<std::string, Session> sessions_;
};

/// The value of cookie `name` in a Cookie header ("a=1; hotbed_session=…"); empty if absent.
std::string cookie_value(const std::string& header, const std::string& name);

}  // namespace hotbed::server
