#include "server/dashboard/login_backoff.h"

#include <algorithm>

namespace hotbed::server {

LoginBackoff::Clock::duration LoginBackoff::shut_out_for(const std::string& address,
                                                         Clock::time_point now) {
  std::lock_guard lock(mutex_);
  const auto it = records_.find(address);
  if (it == records_.end() || now >= it->second.shut_until) return Clock::duration::zero();
  return it->second.shut_until - now;
}

LoginBackoff::Clock::duration LoginBackoff::failed(const std::string& address,
                                                   Clock::time_point now) {
  std::lock_guard lock(mutex_);
  if (records_.size() > 4096 && now - last_forget_ >= std::chrono::minutes(1)) forget_old(now);
  Record& r = records_[address];
  if (r.failures > 0 && now - r.last_failure >= kForgetAfter) r = Record{};  // long quiet
  ++r.failures;
  r.last_failure = now;
  const int beyond = r.failures - kFreeFailures;
  if (beyond <= 0) return Clock::duration::zero();
  Clock::duration wait = kLongestWait;
  if (beyond <= 16)
    wait = std::min<Clock::duration>(kFirstWait * (1 << (beyond - 1)), kLongestWait);
  r.shut_until = now + wait;
  return wait;
}

void LoginBackoff::forget_old(Clock::time_point now) {
  last_forget_ = now;
  std::erase_if(records_, [&](const auto& entry) {
    return now >= entry.second.shut_until && now - entry.second.last_failure >= kForgetAfter;
  });
}

int retry_after_seconds(std::chrono::steady_clock::duration wait) {
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(wait).count();
  return std::max<int>(1, static_cast<int>((ms + 999) / 1000));
}

}  // namespace hotbed::server
