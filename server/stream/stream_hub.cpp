#include "server/stream/stream_hub.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace hotbed::server {

void StreamHub::publish(const std::string& job_id, std::int64_t seq) {
  {
    std::lock_guard lock(mutex_);
    Channel& c = channels_[job_id];
    if (seq > c.latest) c.latest = seq;
  }
  notify(job_id);
}

void StreamHub::publish(const JobEvent& event) {
  {
    std::lock_guard lock(mutex_);
    Channel& c = channels_[event.job_id];
    // Only a run of consecutive seqs answers recent(); a gap starts the run anew.
    if (!c.recent.empty() && c.recent.back().seq + 1 != event.seq) c.recent.clear();
    c.recent.push_back(event);
    if (c.recent.size() > kRecentEvents) c.recent.pop_front();
    if (event.seq > c.latest) c.latest = event.seq;
  }
  notify(event.job_id);
}

std::optional<std::vector<JobEvent>> StreamHub::recent(const std::string& job_id,
                                                       std::int64_t from_seq, int limit) const {
  std::lock_guard lock(mutex_);
  auto it = channels_.find(job_id);
  if (it == channels_.end() || it->second.recent.empty()) return std::nullopt;
  const std::deque<JobEvent>& recent = it->second.recent;
  if (from_seq < recent.front().seq || recent.back().seq < it->second.latest) return std::nullopt;
  std::vector<JobEvent> events;
  if (from_seq > recent.back().seq) return events;
  for (auto e = recent.begin() + (from_seq - recent.front().seq);
       e != recent.end() && static_cast<int>(events.size()) < limit; ++e)
    events.push_back(*e);
  return events;
}

std::vector<JobEvent> StreamHub::newest(const std::string& job_id, int limit) const {
  std::lock_guard lock(mutex_);
  auto it = channels_.find(job_id);
  if (it == channels_.end() || it->second.recent.empty()) return {};
  const std::deque<JobEvent>& recent = it->second.recent;
  if (recent.back().seq < it->second.latest) return {};
  const auto count = std::min<std::size_t>(recent.size(), static_cast<std::size_t>(limit));
  return {recent.end() - static_cast<std::ptrdiff_t>(count), recent.end()};
}

void StreamHub::close(const std::string& job_id) {
  {
    std::lock_guard lock(mutex_);
    channels_[job_id].closed = true;
  }
  notify(job_id);
}

// Listeners are called outside the lock (copied first), so a listener may unsubscribe.
void StreamHub::notify(const std::string& job_id) {
  std::vector<Listener> targets;
  std::int64_t latest = 0;
  bool closed = false;
  {
    std::lock_guard lock(mutex_);
    const Channel& c = channels_[job_id];
    latest = c.latest;
    closed = c.closed;
    for (const auto& [token, listener] : c.listeners) targets.push_back(listener);
  }
  for (const Listener& l : targets) l(latest, closed);
}

std::int64_t StreamHub::subscribe(const std::string& job_id, Listener listener) {
  std::lock_guard lock(mutex_);
  const std::int64_t token = next_token_++;
  channels_[job_id].listeners.emplace(token, std::move(listener));
  return token;
}

void StreamHub::unsubscribe(const std::string& job_id, std::int64_t token) {
  std::lock_guard lock(mutex_);
  auto it = channels_.find(job_id);
  if (it != channels_.end()) it->second.listeners.erase(token);
}

std::int64_t StreamHub::latest(const std::string& job_id) const {
  std::lock_guard lock(mutex_);
  auto it = channels_.find(job_id);
  return it == channels_.end() ? 0 : it->second.latest;
}

bool StreamHub::closed(const std::string& job_id) const {
  std::lock_guard lock(mutex_);
  auto it = channels_.find(job_id);
  return it != channels_.end() && it->second.closed;
}

std::size_t StreamHub::listeners(const std::string& job_id) const {
  std::lock_guard lock(mutex_);
  auto it = channels_.find(job_id);
  return it == channels_.end() ? 0 : it->second.listeners.size();
}

}  // namespace hotbed::server
