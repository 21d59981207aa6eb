#include "server/worker/event_writer.h"

#include <chrono>
#include <utility>

namespace hotbed::server {

namespace {

std::int64_t unix_ms_now() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

EventWriter::EventWriter(JobStore& store, StreamHub& hub, std::string job_id, ErrorSink on_error,
                         DiskFullSink on_disk_full)
    : store_(store),
      hub_(hub),
      job_id_(std::move(job_id)),
      on_error_(std::move(on_error)),
      on_disk_full_(std::move(on_disk_full)),
      thread_([this] { run(); }) {}

EventWriter::~EventWriter() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  work_.notify_one();
  thread_.join();
}

void EventWriter::emit(std::string kind, std::string payload) {
  {
    std::lock_guard lock(mutex_);
    events_.push_back({std::move(kind), std::move(payload)});
  }
  work_.notify_one();
}

void EventWriter::progress(const JobProgress& progress) {
  {
    std::lock_guard lock(mutex_);
    progress_ = progress;
  }
  work_.notify_one();
}

void EventWriter::flush() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return events_.empty() && !progress_ && !busy_; });
}

void EventWriter::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    work_.wait(lock, [&] { return stop_ || !events_.empty() || progress_; });
    if (events_.empty() && !progress_) {
      if (stop_) return;
      continue;
    }
    // Take the whole queue, store it without the lock, so the engine never waits on SQLite.
    std::deque<Pending> events;
    events.swap(events_);
    std::optional<JobProgress> progress = std::exchange(progress_, std::nullopt);
    busy_ = true;
    lock.unlock();
    for (const Pending& event : events) store_event(event);
    if (progress) {
      if (StoreStatus s = store_.update_progress(job_id_, *progress); !s.ok()) {
        on_error_("progress not stored: " + s.error().to_string());
        if (s.error().code == ErrorCode::kResourceExhausted && on_disk_full_) on_disk_full_();
      }
    }
    lock.lock();
    busy_ = false;
    if (events_.empty() && !progress_) idle_.notify_all();
  }
}

void EventWriter::store_event(const Pending& event) {
  auto seq = store_.append_event(job_id_, event.kind, event.payload);
  if (!seq.ok()) {
    on_error_("an event was not stored: " + seq.error().to_string());
    if (seq.error().code == ErrorCode::kResourceExhausted && on_disk_full_) on_disk_full_();
    return;
  }
  hub_.publish(JobEvent{job_id_, *seq, event.kind, event.payload, unix_ms_now()});
}

}  // namespace hotbed::server
