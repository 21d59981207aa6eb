#pragma once
// Where a running job's events go (STYLE.md §5): into the server's store for a job run inside
// the server (worker_pool.cpp's channel), over gRPC for a job run by hotbed-worker on a
// cluster node (server/node/). The engine's observer (job_observer.h) writes to either alike.

#include <string_view>

#include "hotbed/sim/bed_picture.h"
#include "hotbed/v1/service.pb.h"
#include "server/store/job_store.h"

namespace hotbed::server {

class JobEventSink {
 public:
  virtual ~JobEventSink() = default;
  /// Queues `event` under `kind` (job_events.h); never blocks the engine for long.
  virtual void emit(std::string_view kind, const v1::JobEvent& event) = 0;
  /// Queues a progress update; an unsent one may be replaced by the newer one.
  virtual void progress(const JobProgress& progress) = 0;
  /// A line of the job's log.txt only; from any thread.
  virtual void note(v1::LogLevel level, std::string_view text) = 0;
  /// The bed after a snapshot, for the dashboard's live picture; where none is shown (a
  /// cluster node), dropped.
  virtual void picture(const sim::BedPicture& /*picture*/) {}

  /// Each line of `text` as a LogLine event and a line of log.txt.
  void log(std::string_view text);
};

}  // namespace hotbed::server
