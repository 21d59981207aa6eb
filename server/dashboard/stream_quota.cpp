#include "server/dashboard/stream_quota.h"

namespace hotbed::server {

StreamQuota::Admission StreamQuota::acquire(const std::string& identity) {
  std::lock_guard lock(mutex_);
  if (open_ >= total_) return Admission::kServerFull;
  int& mine = by_identity_[identity];
  if (mine >= per_identity_) return Admission::kIdentityFull;
  ++mine;
  ++open_;
  return Admission::kAdmitted;
}

void StreamQuota::release(const std::string& identity) {
  std::lock_guard lock(mutex_);
  const auto it = by_identity_.find(identity);
  if (it == by_identity_.end() || it->second == 0) return;
  --open_;
  if (--it->second == 0) by_identity_.erase(it);
}

int StreamQuota::open() const {
  std::lock_guard lock(mutex_);
  return open_;
}

int StreamQuota::open(const std::string& identity) const {
  std::lock_guard lock(mutex_);
  const auto it = by_identity_.find(identity);
  return it == by_identity_.end() ? 0 : it->second;
}

}  // namespace hotbed::server
