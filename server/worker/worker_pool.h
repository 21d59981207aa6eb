#pragma once
// The workers of hotbed-server (DESIGN.md §5, STYLE.md §5): threads that claim QUEUED jobs from
// the JobStore and run each with sim::run(params, options, observer, stop). Every outcome is
// recorded in the store: a finished run SUCCEEDED, any failure FAILED with its message, a
// cancelled run CANCELLED. What the run reports becomes the job's numbered events (StatsFrame,
// StateChange, LogLine as hotbed.v1.JobEvent, see job_events.h), each published on the
// StreamHub as soon as it is stored. A job's directory DIR/jobs/<id>/ receives case.json,
// log.txt and what sim::run writes (results.h5, results.xmf, checkpoint.h5).
//
// A job stopped for a server shutdown (stop(true)) stays RUNNING with its checkpoint written;
// JobStore::requeue_running() at the next start puts it back in the queue and a worker resumes
// it from DIR/jobs/<id>/checkpoint.h5, so its results equal those of an uninterrupted run.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/params/case_params.h"
#include "hotbed/sim/run.h"
#include "server/queue/cancel_registry.h"
#include "server/store/job_store.h"
#include "server/stream/stream_hub.h"
#include "server/worker/throughput_average.h"

namespace hotbed::server {

struct WorkerOptions {
  int total_threads = 0;   ///< engine threads shared by every running job; 0: every core
  int max_concurrent = 1;  ///< jobs run at once, one worker thread each; values < 1 count as 1
  /// When set, replaces every case's output.checkpoint_interval [s] (0: only at the end), e.g.
  /// to bound what a crash can lose; unset: each job checkpoints as its case says.
  std::optional<double> checkpoint_interval_override;
  /// How often an idle worker looks at the queue when notify() is not called.
  std::chrono::milliseconds poll_interval{250};
  /// Called on the worker thread when a job ran from its start to its end (not a resumed one),
  /// e.g. to refine the cost model (cost_calibration.h).
  std::function<void(const params::CaseParams&, const sim::RunSummary&)> on_completed;
};

/// max_concurrent worker threads sharing one JobStore, StreamHub and CancelRegistry. Thread-safe.
class WorkerPool {
 public:
  WorkerPool(JobStore& store, StreamHub& hub, CancelRegistry& cancels, WorkerOptions options);
  /// stop(true) if still running.
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Launches the worker threads; they claim jobs until stop(). No effect while running. Call
  /// JobStore::requeue_running() before the first start of a server.
  void start();

  /// Wakes idle workers to look at the queue now (after a submit).
  void notify();

  /// Stops claiming jobs and waits for every worker thread to end. `drain` true (SIGTERM): the
  /// running jobs stop at once, each writing its checkpoint, and stay RUNNING in the store for
  /// requeue_running() to resume at the next start. `drain` false: the running jobs run to their
  /// end first. A job whose cancel was requested ends CANCELLED either way.
  void stop(bool drain);

  /// Whether the worker threads are running (between start() and stop()).
  bool running() const;
  /// Worker threads, i.e. jobs run at once (max_concurrent, at least 1).
  int workers() const { return workers_; }
  /// Engine threads each job runs with: total_threads / max_concurrent, at least 1.
  int threads_per_job() const { return threads_per_job_; }
  /// Jobs being run now.
  int busy() const;
  /// Measured throughput [particle-steps/s]: exponential average over the runs that finished
  /// here (throughput_average.h); 0 until one has.
  double particle_steps_per_second() const { return throughput_.value(); }

 private:
  void work();
  void run_job(const JobRecord& job);

  JobStore& store_;
  StreamHub& hub_;
  CancelRegistry& cancels_;
  WorkerOptions options_;
  int workers_ = 1;
  int threads_per_job_ = 1;

  std::mutex stop_mutex_;  ///< held by the stop() that joins the threads
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::uint64_t wakeups_ = 0;     ///< bumped by notify(), so a waiting worker sees it
  std::uint64_t generation_ = 0;  ///< bumped by start(), so a late stop() leaves new threads be
  bool started_ = false;
  bool stopping_ = false;
  bool draining_ = false;
  std::set<std::string> active_;  ///< ids of the jobs being run now
  ThroughputAverage throughput_;
  std::vector<std::thread> threads_;
};

}  // namespace hotbed::server
