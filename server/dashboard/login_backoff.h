#pragma once
// Wrong tokens from one client address back off (the dashboard's /api/login and bearer
// tokens): the first kFreeFailures wrong tokens are only refused (401); the n-th beyond them
// shuts that address out for kFirstWait · 2^(n−1), at most kLongestWait, during which every
// attempt from it — a right token too — is answered 429 with Retry-After and its token is not
// even looked at. Guessing a 32-character token is hopeless at that pace (a 1-s start doubles
// past five minutes within ten tries). A right token does not clear the count (else anyone
// holding one token could guess at others' without end, five at a time); an address is
// forgotten kForgetAfter after its last failure. Another address is never affected.
// Thread-safe.

#include <chrono>
#include <map>
#include <mutex>
#include <string>

namespace hotbed::server {

class LoginBackoff {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr int kFreeFailures = 5;
  static constexpr auto kFirstWait = std::chrono::seconds(1);
  static constexpr auto kLongestWait = std::chrono::seconds(300);
  static constexpr auto kForgetAfter = std::chrono::hours(1);

  /// How long `address` must still wait before a token of it is looked at (0: not at all).
  Clock::duration shut_out_for(const std::string& address, Clock::time_point now);
  /// A wrong token from `address`; returns how long it is now shut out (0 while free).
  Clock::duration failed(const std::string& address, Clock::time_point now);

 private:
  struct Record {
    int failures = 0;
    Clock::time_point last_failure;
    Clock::time_point shut_until;
  };
  void forget_old(Clock::time_point now);

  std::mutex mutex_;
  std::map<std::string, Record> records_;
  Clock::time_point last_forget_{};
};

/// Whole seconds for a Retry-After header: `wait` rounded up, at least 1.
int retry_after_seconds(std::chrono::steady_clock::duration wait);

}  // namespace hotbed::server
