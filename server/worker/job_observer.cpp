#include "server/worker/job_observer.h"

#include <algorithm>

#include "server/worker/job_events.h"

namespace hotbed::server {

namespace {
/// Events read per call when a resumed job looks for its last stored frame.
constexpr int kScanPage = 1000;
}  // namespace

EarlierRuns scan_earlier_runs(JobStore& store, const std::string& id) {
  EarlierRuns earlier;
  std::int64_t from = 1;
  for (;;) {
    auto page = store.events(id, from, kScanPage);
    if (!page.ok() || page->empty()) break;
    for (const JobEvent& stored : *page) {
      v1::JobEvent event;
      if (stored.kind != kFrameEventKind || !event.ParseFromString(stored.payload)) continue;
      if (!event.has_stats_frame()) continue;
      earlier.last_frame_step = std::max(earlier.last_frame_step, event.stats_frame().step());
      earlier.wall_seconds = event.stats_frame().progress().wall_seconds();
    }
    from = page->back().seq + 1;
    if (static_cast<int>(page->size()) < kScanPage) break;
  }
  return earlier;
}

void JobObserver::on_frame(const stats::FrameStats& frame, const sim::Progress& progress) {
  last_ = progress;
  has_progress_ = true;
  flushed_ = false;
  if (frame.step > earlier_.last_frame_step)
    sink_.emit(kFrameEventKind,
               frame_event(frame, progress_message(progress, earlier_.wall_seconds)));
  const auto now = std::chrono::steady_clock::now();
  if (!progress_written_ || now - last_write_ >= kProgressEvery) write_progress(now);
}

void JobObserver::on_log(const std::string& line) { sink_.log(line); }

void JobObserver::on_alarm(const sim::Alarm& alarm) {
  if (alarm.step <= earlier_.last_frame_step) return;  // raised and stored by an earlier run
  sink_.note(v1::LOG_LEVEL_WARNING, "defluidization alarm: " + alarm.message);
  sink_.emit(kAlarmEventKind, alarm_event(alarm));
}

void JobObserver::flush() {
  if (has_progress_ && !flushed_) write_progress(std::chrono::steady_clock::now());
}

void JobObserver::write_progress(std::chrono::steady_clock::time_point now) {
  JobProgress p;
  p.step = last_.step;
  p.total_steps = last_.total_steps;
  p.simulated_time_s = last_.time;
  p.end_time_s = last_.end_time;
  p.particle_steps_per_s = last_.particle_steps_per_second;
  sink_.progress(p);
  last_write_ = now;
  progress_written_ = true;
  flushed_ = true;
}

}  // namespace hotbed::server
