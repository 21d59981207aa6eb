#pragma once
// In-memory fan-out of each job's numbered events to any number of watchers. The durable copy
// of every event is the JobStore's job_events table; the hub tells watchers that events up to
// some seq exist and keeps the newest kRecentEvents of each job, so that live watchers read
// them from memory instead of querying the store once per event each. A slow watcher never
// slows the engine (a publish is a copy under a lock and calls to listeners that must not block).

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "server/store/job_store.h"
#include "server/stream/bed_picture_board.h"

namespace hotbed::server {

class StreamHub {
 public:
  /// Called with the highest stored seq and whether the job's stream is finished.
  using Listener = std::function<void(std::int64_t latest_seq, bool closed)>;

  /// Events of one job kept in memory for live watchers.
  static constexpr std::size_t kRecentEvents = 512;

  /// The event `seq` of `job_id` is stored; wakes the job's listeners.
  void publish(const std::string& job_id, std::int64_t seq);
  /// `event` is stored: keeps a copy among the job's recent events, wakes its listeners.
  /// Events of a job must be published in seq order.
  void publish(const JobEvent& event);
  /// Up to `limit` of the recent events of `job_id` with seq >= from_seq, when the recent ones
  /// reach back to from_seq (empty when from_seq is past the latest); nullopt when the store
  /// must be asked instead.
  std::optional<std::vector<JobEvent>> recent(const std::string& job_id, std::int64_t from_seq,
                                              int limit) const;
  /// The newest `limit` of the recent events of `job_id` (fewer when it holds fewer), oldest
  /// first; empty when the newest event published is not among them.
  std::vector<JobEvent> newest(const std::string& job_id, int limit) const;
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
  /// The running jobs' newest bed pictures, which live beside their events but are not events
  /// (never stored, too large to send each watcher).
  BedPictureBoard& pictures() { return pictures_; }
  const BedPictureBoard& pictures() const { return pictures_; }

 private:
  struct Channel {
    std::int64_t latest = 0;
    bool closed = false;
    std::map<std::int64_t, Listener> listeners;
    std::deque<JobEvent> recent;  ///< consecutive seqs, the newest last
  };
  void notify(const std::string& job_id);

  mutable std::mutex mutex_;
  std::map<std::string, Channel> channels_;
  std::int64_t next_token_ = 1;
  BedPictureBoard pictures_;
};

}  // namespace hotbed::server
