#include "server/dashboard/sse_message_cache.h"

#include <algorithm>

namespace hotbed::server {

std::shared_ptr<const SseMessageCache::Message> SseMessageCache::find(const std::string& job_id,
                                                                      std::int64_t seq) {
  std::lock_guard lock(mutex_);
  const auto job = jobs_.find(job_id);
  if (job == jobs_.end()) return nullptr;
  job->second.last_used = ++clock_;
  const auto it = job->second.by_seq.find(seq);
  return it == job->second.by_seq.end() ? nullptr : it->second;
}

void SseMessageCache::put(const std::string& job_id, std::int64_t seq,
                          std::shared_ptr<const Message> message) {
  std::lock_guard lock(mutex_);
  Job& job = jobs_[job_id];
  job.last_used = ++clock_;
  job.by_seq[seq] = std::move(message);
  while (job.by_seq.size() > kPerJob) job.by_seq.erase(job.by_seq.begin());  // the oldest
  if (jobs_.size() <= kJobs) return;
  const auto stalest = std::min_element(
      jobs_.begin(), jobs_.end(),
      [](const auto& a, const auto& b) { return a.second.last_used < b.second.last_used; });
  jobs_.erase(stalest);
}

}  // namespace hotbed::server
