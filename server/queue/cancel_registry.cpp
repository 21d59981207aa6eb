#include "server/queue/cancel_registry.h"

namespace hotbed::server {

std::stop_token CancelRegistry::add(const std::string& job_id) {
  std::lock_guard lock(mutex_);
  return sources_.try_emplace(job_id).first->second.get_token();
}

bool CancelRegistry::request_stop(const std::string& job_id) {
  std::lock_guard lock(mutex_);
  const auto it = sources_.find(job_id);
  if (it == sources_.end()) return false;
  // Stop callbacks run here, under the lock; sim::run only polls its token, so none blocks.
  it->second.request_stop();
  return true;
}

std::size_t CancelRegistry::request_stop_all() {
  std::lock_guard lock(mutex_);
  for (auto& [id, source] : sources_) source.request_stop();
  return sources_.size();
}

void CancelRegistry::remove(const std::string& job_id) {
  std::lock_guard lock(mutex_);
  sources_.erase(job_id);
}

bool CancelRegistry::contains(const std::string& job_id) const {
  std::lock_guard lock(mutex_);
  return sources_.count(job_id) != 0;
}

bool CancelRegistry::stop_requested(const std::string& job_id) const {
  std::lock_guard lock(mutex_);
  const auto it = sources_.find(job_id);
  return it != sources_.end() && it->second.stop_requested();
}

std::size_t CancelRegistry::size() const {
  std::lock_guard lock(mutex_);
  return sources_.size();
}

}  // namespace hotbed::server
