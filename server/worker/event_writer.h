#pragma once
// Stores a running job's events and progress on a thread of its own, so that the engine thread
// that reports them never waits for SQLite (synchronous=FULL makes every commit an fsync) or for
// watchers reading the store. Events are stored in the order they were emitted, each published
// on the StreamHub (with its payload, for live watchers) as soon as it is stored; progress
// updates are coalesced to the newest. flush() waits until everything emitted so far is stored.
//
// What a crash loses is what the thread had not stored yet: frames, which the resumed run
// reports again (it stores frames past the last stored one), never a state change, because the
// worker flushes before and after each transition.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "server/store/job_store.h"
#include "server/stream/stream_hub.h"

namespace hotbed::server {

class EventWriter {
 public:
  /// Called on the writer thread with a description of a failed store write.
  using ErrorSink = std::function<void(const std::string&)>;
  /// Called on the writer thread when a write failed because the disk is full.
  using DiskFullSink = std::function<void()>;

  EventWriter(JobStore& store, StreamHub& hub, std::string job_id, ErrorSink on_error,
              DiskFullSink on_disk_full = {});
  /// Stores what is pending, then ends the thread.
  ~EventWriter();
  EventWriter(const EventWriter&) = delete;
  EventWriter& operator=(const EventWriter&) = delete;

  /// Queues an event of `kind` with its serialized JobEvent `payload`.
  void emit(std::string kind, std::string payload);
  /// Queues a progress update; one not yet stored is replaced by the newer one.
  void progress(const JobProgress& progress);
  /// Blocks until every event and progress update queued before the call is stored.
  void flush();

 private:
  struct Pending {
    std::string kind;
    std::string payload;
  };
  void run();
  void store_event(const Pending& event);

  JobStore& store_;
  StreamHub& hub_;
  const std::string job_id_;
  ErrorSink on_error_;
  DiskFullSink on_disk_full_;

  std::mutex mutex_;
  std::condition_variable work_;  ///< something was queued, or stop
  std::condition_variable idle_;  ///< the queue ran empty
  std::deque<Pending> events_;
  std::optional<JobProgress> progress_;
  bool busy_ = false;  ///< the thread is storing what it took from the queue
  bool stop_ = false;
  std::thread thread_;  ///< last: starts once the members above exist
};

}  // namespace hotbed::server
