#pragma once
// Turns what sim::run reports (frames, log lines, alarms, progress) into a job's events on a
// JobEventSink, the same for a job run inside the server and one run on a cluster node. A
// resumed job does not report again what an earlier attempt stored: frames and alarms at or
// before the last stored frame's step are skipped, and the wall time carries on from it.

#include <chrono>
#include <cstdint>
#include <string>

#include "hotbed/sim/run.h"
#include "server/store/job_store.h"
#include "server/worker/job_event_sink.h"

namespace hotbed::server {

/// What the earlier attempts of a resumed job left in its events.
struct EarlierRuns {
  std::int64_t last_frame_step = -1;  ///< step of the last stored frame; -1: none
  double wall_seconds = 0.0;          ///< wall-clock time they spent, as of that frame [s]
};

/// Reads job `id`'s stored events for its last frame.
EarlierRuns scan_earlier_runs(JobStore& store, const std::string& id);

class JobObserver : public sim::Observer {
 public:
  /// Least wall-clock time between two progress updates (every frame is an event anyway).
  static constexpr auto kProgressEvery = std::chrono::milliseconds(200);

  JobObserver(JobEventSink& sink, EarlierRuns earlier) : sink_(sink), earlier_(earlier) {}

  void on_frame(const stats::FrameStats& frame, const sim::Progress& progress) override;
  void on_log(const std::string& line) override;
  void on_alarm(const sim::Alarm& alarm) override;
  void on_snapshot(const sim::BedPicture& picture) override { sink_.picture(picture); }

  /// Sends the latest progress if a frame came after the last update.
  void flush();

 private:
  void write_progress(std::chrono::steady_clock::time_point now);

  JobEventSink& sink_;
  EarlierRuns earlier_;
  sim::Progress last_;
  bool has_progress_ = false;
  bool progress_written_ = false;
  bool flushed_ = true;
  std::chrono::steady_clock::time_point last_write_;
};

}  // namespace hotbed::server
