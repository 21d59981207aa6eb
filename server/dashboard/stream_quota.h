#pragma once
// How many dashboard event streams may be open: at most `total` in all, so that the server's
// memory and the hub's fan-out stay bounded, and at most `per_identity` of one identity, so
// that one misbehaving script (or a team's forgotten tabs) cannot take every stream from the
// others. A stream beyond the first cap is refused with 503, beyond the second with 429,
// both with Retry-After (dashboard_server.cpp). Thread-safe.

#include <map>
#include <mutex>
#include <string>

namespace hotbed::server {

class StreamQuota {
 public:
  enum class Admission { kAdmitted, kServerFull, kIdentityFull };

  StreamQuota(int total, int per_identity) : total_(total), per_identity_(per_identity) {}

  /// Takes one stream for `identity` when both caps allow it.
  Admission acquire(const std::string& identity);
  /// Gives back one stream that acquire() admitted.
  void release(const std::string& identity);

  int open() const;
  int open(const std::string& identity) const;

 private:
  const int total_;
  const int per_identity_;
  mutable std::mutex mutex_;
  int open_ = 0;
  std::map<std::string, int> by_identity_;
};

}  // namespace hotbed::server
