#include "server/service/watch_reactor.h"

#include <google/protobuf/util/time_util.h>

#include "server/events/job_transition.h"
#include "server/service/job_convert.h"
#include "server/service/rich_status.h"

namespace hotbed::server {
namespace {

class FailedWatch : public grpc::ServerWriteReactor<v1::JobEvent> {
 public:
  explicit FailedWatch(const grpc::Status& status) { Finish(status); }
  void OnDone() override { delete this; }
};

}  // namespace

grpc::ServerWriteReactor<v1::JobEvent>* WatchReactor::failed(const grpc::Status& status) {
  return new FailedWatch(status);
}

WatchReactor::WatchReactor(ServiceContext& ctx, std::string owner, std::string job_id,
                           std::int64_t from_seq, bool already_terminal)
    : ctx_(ctx),
      owner_(std::move(owner)),
      job_id_(std::move(job_id)),
      already_terminal_(already_terminal),
      watch_id_(ctx.next_watch_id()),
      next_seq_(from_seq) {}

grpc::ServerWriteReactor<v1::JobEvent>* WatchReactor::start(ServiceContext& ctx, std::string owner,
                                                            std::string job_id,
                                                            std::int64_t from_seq,
                                                            bool already_terminal) {
  auto reactor = std::make_shared<WatchReactor>(ctx, std::move(owner), std::move(job_id), from_seq,
                                                already_terminal);
  WatchReactor* raw = reactor.get();
  raw->self_ = reactor;
  ctx.add_watch(raw->watch_id_, reactor);
  // Subscribe before the first store read, so that no event stored meanwhile goes unnoticed.
  std::weak_ptr<WatchReactor> weak = reactor;
  raw->hub_token_ = ctx.hub.subscribe(raw->job_id_, [weak](std::int64_t, bool) {
    if (auto r = weak.lock()) r->wake();
  });
  {
    std::lock_guard lock(raw->mutex_);
    raw->subscribed_ = true;
  }
  raw->wake();
  return raw;
}

void WatchReactor::wake() {
  if (wake_posted_.exchange(true)) return;
  std::weak_ptr<WatchReactor> weak = weak_from_this();
  ctx_.runner.post([weak] {
    if (auto r = weak.lock()) {
      r->wake_posted_.store(false);
      r->pump();
    }
  });
}

void WatchReactor::shut_down() {
  {
    std::lock_guard lock(mutex_);
    shutdown_ = true;
  }
  wake();
}

bool WatchReactor::refill() {
  // Live events come from the hub's memory; older ones (a late watcher's history) from the store.
  std::vector<JobEvent> events;
  if (auto recent = ctx_.hub.recent(job_id_, next_seq_, ctx_.options.watch_batch)) {
    events = std::move(*recent);
  } else {
    auto batch = ctx_.store.events(job_id_, next_seq_, ctx_.options.watch_batch);
    if (!batch) {
      status_ = from_store_error(batch.error(), job_id_);
      return false;
    }
    events = std::move(*batch);
  }
  for (const JobEvent& stored : events) {
    auto event = to_proto(stored);
    if (!event) {
      // Keep the numbering without gaps even for a payload this build cannot read.
      event.emplace();
      event->set_seq(static_cast<std::uint64_t>(stored.seq));
      *event->mutable_time() =
          google::protobuf::util::TimeUtil::MillisecondsToTimestamp(stored.time_ms);
    }
    buffer_.push_back(std::move(*event));
  }
  return true;
}

void WatchReactor::arm_heartbeat_locked() {
  if (heartbeat_armed_ || finished_) return;
  heartbeat_armed_ = true;
  std::weak_ptr<WatchReactor> weak = weak_from_this();
  ctx_.runner.post_at(last_write_ + ctx_.options.heartbeat_interval, [weak] {
    if (auto r = weak.lock()) r->on_heartbeat_timer();
  });
}

void WatchReactor::pump() {
  Action action = Action::kNone;
  {
    std::lock_guard lock(mutex_);
    if (finished_ || done_ || writing_ || !subscribed_) return;
    if (cancelled_) {
      status_ = grpc::Status::CANCELLED;
      action = Action::kFinish;
    } else if (shutdown_) {
      status_ = grpc::Status(
          grpc::StatusCode::UNAVAILABLE,
          "the server is shutting down; call again from seq " + std::to_string(next_seq_));
      action = Action::kFinish;
    } else if (terminal_sent_) {
      status_ = grpc::Status::OK;
      action = Action::kFinish;
    } else {
      bool ok = true;
      if (buffer_.empty()) ok = refill();
      // A job this server is running announces every event and its end on the hub: nothing
      // to ask the store until it does (the heartbeat still checks that the job exists).
      const bool live = !check_store_ && ctx_.hub.latest(job_id_) > 0 && !ctx_.hub.closed(job_id_);
      check_store_ = false;
      if (ok && buffer_.empty() && !live) {
        // Nothing stored past next_seq_: learn whether more can come, then look once more,
        // so that an event stored just before the job ended is not missed.
        const bool hub_closed = ctx_.hub.closed(job_id_);
        auto job = ctx_.store.get(owner_, job_id_);
        if (!job) {
          status_ = job.error().code == ErrorCode::kNotFound
                        ? job_not_found(job_id_, "job " + job_id_ + " was deleted")
                        : from_store_error(job.error(), job_id_);
          ok = false;
        } else {
          ok = refill();
          if (ok && buffer_.empty()) {
            const bool terminal = is_terminal(job->state);
            if (hub_closed || (terminal && already_terminal_)) {
              status_ = grpc::Status::OK;
              action = Action::kFinish;
            } else if (terminal) {
              const auto now = Clock::now();
              if (!terminal_seen_) terminal_seen_ = now;
              if (now - *terminal_seen_ >= kTerminalEventGrace) {
                status_ = grpc::Status::OK;
                action = Action::kFinish;
              } else {
                std::weak_ptr<WatchReactor> weak = weak_from_this();
                ctx_.runner.post_after(kTerminalEventGrace, [weak] {
                  if (auto r = weak.lock()) r->pump();
                });
              }
            }
          }
        }
      }
      if (!ok) {
        action = Action::kFinish;
      } else if (!buffer_.empty()) {
        current_ = std::move(buffer_.front());
        buffer_.pop_front();
        next_seq_ = static_cast<std::int64_t>(current_.seq()) + 1;
        last_sent_seq_ = current_.seq();
        terminal_sent_ = is_terminal_event(current_);
        action = Action::kWrite;
      }
    }
    if (action == Action::kWrite) {
      writing_ = true;
      last_write_ = Clock::now();
    } else if (action == Action::kFinish) {
      finished_ = true;
    } else {
      arm_heartbeat_locked();
    }
  }
  if (action == Action::kWrite) {
    StartWrite(&current_);
  } else if (action == Action::kFinish) {
    Finish(status_);
  }
}

void WatchReactor::on_heartbeat_timer() {
  bool write = false;
  {
    std::lock_guard lock(mutex_);
    heartbeat_armed_ = false;
    if (finished_ || done_) return;
    const bool idle = !writing_ && buffer_.empty() && !terminal_sent_ && !shutdown_ &&
                      !cancelled_ && Clock::now() - last_write_ >= ctx_.options.heartbeat_interval;
    if (!idle) {
      if (!writing_) arm_heartbeat_locked();  // a write in flight re-arms through pump()
      return;
    }
    auto job = ctx_.store.get(owner_, job_id_);
    if (job) {
      current_.Clear();
      current_.set_seq(last_sent_seq_);
      *current_.mutable_time() =
          google::protobuf::util::TimeUtil::MillisecondsToTimestamp(now_ms());
      auto* beat = current_.mutable_heartbeat();
      beat->set_state(to_proto(job->state));
      copy_progress(job->progress, *beat->mutable_progress());
      writing_ = true;
      write = true;
      last_write_ = Clock::now();
    }
  }
  if (write) {
    StartWrite(&current_);
  } else {
    {
      std::lock_guard lock(mutex_);
      check_store_ = true;
    }
    pump();  // the job is gone: pump() ends the stream with NOT_FOUND
  }
}

void WatchReactor::OnWriteDone(bool ok) {
  {
    std::lock_guard lock(mutex_);
    writing_ = false;
    if (!ok) cancelled_ = true;
  }
  pump();
}

void WatchReactor::OnCancel() {
  {
    std::lock_guard lock(mutex_);
    cancelled_ = true;
  }
  wake();
}

void WatchReactor::OnDone() {
  {
    std::lock_guard lock(mutex_);
    done_ = true;
  }
  ctx_.hub.unsubscribe(job_id_, hub_token_);
  ctx_.remove_watch(watch_id_);
  ctx_.release_stream(owner_);
  std::shared_ptr<WatchReactor> keep = std::move(self_);
  // `keep` may be the last owner: the reactor goes when this function returns.
}

}  // namespace hotbed::server
