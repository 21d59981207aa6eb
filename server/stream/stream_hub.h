#pragma once
// In-memory fan-out of each job's numbered events to any number of watchers. The durable copy
// of every event is the JobStore's job_events table; the hub only tells watchers that events
// up to some seq exist, so a slow watcher never slows the engine (a publish is a few atomic
// operations and calls to listeners that must not block).

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>

namespace hotbed::server {

class StreamHub {
 public:
  /// Called with the highest stored seq and whether the job's stream is finished.
  using Listener = std::function<void(std::int64_t latest_seq, bool closed)>;

  /// The event `seq` of `job_id` is stored; wakes the job's listeners.
  void publish(const std::string& job_id, std::int64_t seq);
  /// The job reached a terminal state: no event follows; listeners are told once more.
  void close(const std::string& job_id);
  /// Registers `listener` for `job_id`; returns a token for unsubscribe(). The listener runs on
  /// the publishing thread and must return quickly.
  std::int64_t subscribe(const std::string& job_id, Listener listener);
  void unsubscribe(const std::string& job_id, std::int64_t token);
  /// The highest seq published for `job_id` (0 if none) and whether it is closed.
  std::int64_t latest(const std::string& job_id) const;
  bool closed(const std::string& job_id) const;
  /// Listeners of `job_id` now registered.
  std::size_t listeners(const std::string& job_id) const;

 private:
  struct Channel {
    std::int64_t latest = 0;
    bool closed = false;
    std::map<std::int64_t, Listener> listeners;
  };
  void notify(const std::string& job_id);

  mutable std::mutex mutex_;
  std::map<std::string, Channel> channels_;
  std::int64_t next_token_ = 1;
};

}  // namespace hotbed::server
