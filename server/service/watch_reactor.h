#pragma once
// The WatchJob stream of one call (STYLE.md: one reactor per streaming RPC): the stored
// history from from_seq, then live events as the StreamHub announces them, one write in flight
// at a time, heartbeats while idle, OK after the terminal StateChange. The hub listener only
// posts a wake-up to the service's TaskRunner; store reads and writes happen in the reactor's
// own chain (start, OnWriteDone, posted wake-ups and timers), never on the publisher's thread.

#include <grpcpp/grpcpp.h>

#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>

#include "hotbed/v1/service.pb.h"
#include "server/service/service_context.h"

namespace hotbed::server {

class WatchReactor : public grpc::ServerWriteReactor<v1::JobEvent>,
                     public std::enable_shared_from_this<WatchReactor> {
 public:
  /// A reactor that ends the call at once with `status`.
  static grpc::ServerWriteReactor<v1::JobEvent>* failed(const grpc::Status& status);

  /// Starts streaming job `job_id` of `owner` from `from_seq` (>= 1). The caller has checked
  /// the job exists for the owner, from_seq's range and taken a stream slot for `owner`, which
  /// the reactor gives back when done. `already_terminal`: the job was terminal when checked.
  static grpc::ServerWriteReactor<v1::JobEvent>* start(ServiceContext& ctx, std::string owner,
                                                       std::string job_id, std::int64_t from_seq,
                                                       bool already_terminal);

  /// Ends the stream with UNAVAILABLE as soon as no write is in flight (server shutdown).
  void shut_down();

  void OnWriteDone(bool ok) override;
  void OnCancel() override;
  void OnDone() override;

  WatchReactor(ServiceContext& ctx, std::string owner, std::string job_id, std::int64_t from_seq,
               bool already_terminal);

 private:
  using Clock = std::chrono::steady_clock;

  // What pump() decided to do once the lock is released.
  enum class Action { kNone, kWrite, kFinish };

  /// Sends the next event, or finishes, or arms the heartbeat; any thread but the hub's.
  void pump();
  /// Posts pump() to the runner once per burst of hub notifications.
  void wake();
  /// The heartbeat timer fired.
  void on_heartbeat_timer();
  /// Refills buffer_ from the store; false (and status_ set) when the store failed.
  bool refill();
  /// Arms the heartbeat timer if it is not armed; needs mutex_.
  void arm_heartbeat_locked();

  ServiceContext& ctx_;
  const std::string owner_;
  const std::string job_id_;
  const bool already_terminal_;
  const std::uint64_t watch_id_;
  std::shared_ptr<WatchReactor> self_;  ///< keeps the reactor alive until OnDone
  std::int64_t hub_token_ = 0;
  std::atomic<bool> wake_posted_{false};

  std::mutex mutex_;
  std::int64_t next_seq_;
  std::uint64_t last_sent_seq_ = 0;  ///< seq a heartbeat repeats: the last sent here, 0 before
  std::deque<v1::JobEvent> buffer_;
  v1::JobEvent current_;  ///< the message being written; alive until OnWriteDone
  bool writing_ = false;
  bool finished_ = false;
  bool done_ = false;
  bool cancelled_ = false;
  bool shutdown_ = false;
  bool terminal_sent_ = false;
  bool heartbeat_armed_ = false;
  bool subscribed_ = false;
  bool check_store_ = false;  ///< the next pump() asks the store even for a live job
  std::optional<Clock::time_point> terminal_seen_;  ///< store said terminal, no event yet
  Clock::time_point last_write_ = Clock::now();
  grpc::Status status_;
};

}  // namespace hotbed::server
