#include "server/worker/worker_pool.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string_view>
#include <system_error>
#include <utility>

#include "hotbed/sim/run.h"
#include "hotbed/stats/frame_stats.h"
#include "server/worker/event_writer.h"
#include "server/worker/job_event_sink.h"
#include "server/worker/job_events.h"
#include "server/worker/job_log_file.h"
#include "server/worker/job_observer.h"
#include "server/worker/job_preparation.h"

namespace hotbed::server {

namespace {

namespace fs = std::filesystem;

// One job's event channel inside the server: queues each event for the job's EventWriter
// (which stores it and publishes it off the engine thread), and mirrors what happens in the
// job's log.txt. A store failure here costs the event, never the run; it is noted in log.txt.
class JobChannel : public JobEventSink {
 public:
  JobChannel(JobStore& store, StreamHub& hub, std::string id, const fs::path& log_file)
      : hub_(hub),
        id_(id),
        log_(log_file),
        writer_(
            store, hub, std::move(id),
            [this](const std::string& what) { note(v1::LOG_LEVEL_ERROR, what); },
            [this] { disk_full(); }) {}

  /// What to do, once, when the store finds the disk full (stop the run): set before it runs.
  void on_disk_full(std::function<void()> stop) {
    std::lock_guard lock(stop_mutex_);
    stop_for_disk_ = std::move(stop);
  }
  /// Whether the store found the disk full while the job ran.
  bool found_disk_full() const { return disk_full_.load(); }

  void emit(std::string_view kind, const v1::JobEvent& event) override {
    std::string payload;
    if (!event.SerializeToString(&payload)) {
      note(v1::LOG_LEVEL_ERROR, "an event of kind " + std::string(kind) + " could not be encoded");
      return;
    }
    writer_.emit(std::string(kind), std::move(payload));
  }

  void progress(const JobProgress& p) override { writer_.progress(p); }
  void note(v1::LogLevel level, std::string_view text) override { log_.note(level, text); }
  void picture(const sim::BedPicture& picture) override { hub_.pictures().put(id_, picture); }

  /// Waits until every event and progress update so far is stored.
  void flush() { writer_.flush(); }

  /// A StateChange event, and a line of log.txt.
  void state(std::optional<JobState> from, JobState to, const std::string& message) {
    note(v1::LOG_LEVEL_INFO,
         "state " + std::string(job_state_name(to)) + (message.empty() ? "" : ": " + message));
    emit(kStateEventKind, state_event(from, to, message));
  }

 private:
  // A job whose frames and progress cannot be stored is stopped, and then fails naming the
  // disk (the store keeps its reserve for that transition).
  void disk_full() {
    if (disk_full_.exchange(true)) return;
    std::function<void()> stop;
    {
      std::lock_guard lock(stop_mutex_);
      stop = stop_for_disk_;
    }
    if (stop) stop();
  }

  StreamHub& hub_;
  std::string id_;
  std::atomic<bool> disk_full_{false};
  std::mutex stop_mutex_;
  std::function<void()> stop_for_disk_;
  JobLogFile log_;
  EventWriter writer_;  ///< last: its thread may call note() until it is joined
};

}  // namespace

WorkerPool::WorkerPool(JobStore& store, StreamHub& hub, CancelRegistry& cancels,
                       WorkerOptions options)
    : store_(store), hub_(hub), cancels_(cancels), options_(std::move(options)) {
  workers_ = std::max(1, options_.max_concurrent);
  threads_per_job_ = std::max(1, sim::resolve_threads(options_.total_threads) / workers_);
}

WorkerPool::~WorkerPool() { stop(true); }

void WorkerPool::start() {
  std::lock_guard lock(mutex_);
  if (started_) return;
  started_ = true;
  ++generation_;
  stopping_ = false;
  draining_ = false;
  try {
    for (int i = 0; i < workers_; ++i) threads_.emplace_back([this] { work(); });
  } catch (const std::system_error&) {
    // Fewer threads than asked for: the ones that started serve the queue.
  }
}

void WorkerPool::notify() {
  {
    std::lock_guard lock(mutex_);
    ++wakeups_;
  }
  wake_.notify_all();
}

void WorkerPool::stop(bool drain) {
  std::uint64_t generation = 0;
  {
    std::lock_guard lock(mutex_);
    if (!started_) return;
    stopping_ = true;
    generation = generation_;
    if (drain) {
      draining_ = true;
      for (const std::string& id : active_) cancels_.request_stop(id);
    }
  }
  wake_.notify_all();
  // One caller joins; a concurrent one (say, a drain after a plain stop) waits for it.
  std::lock_guard serial(stop_mutex_);
  std::vector<std::thread> threads;
  {
    std::lock_guard lock(mutex_);
    if (generation != generation_ || !started_) return;
    threads.swap(threads_);
  }
  for (std::thread& t : threads)
    if (t.joinable()) t.join();
  std::lock_guard lock(mutex_);
  started_ = false;
  stopping_ = false;
  draining_ = false;
}

bool WorkerPool::running() const {
  std::lock_guard lock(mutex_);
  return started_ && !stopping_;
}

int WorkerPool::busy() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(active_.size());
}

void WorkerPool::work() {
  for (;;) {
    std::uint64_t seen = 0;
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
      seen = wakeups_;
    }
    auto claimed = store_.next_queued();
    if (claimed.ok() && claimed->has_value()) {
      const JobRecord& job = **claimed;
      try {
        run_job(job);
      } catch (const std::exception& e) {
        // Nothing escapes a worker: the job fails with what went wrong.
        {
          std::lock_guard lock(mutex_);
          cancels_.remove(job.id);
          active_.erase(job.id);
        }
        const std::string message = std::string("internal error: ") + e.what();
        if (store_.transition(job.id, JobState::kRunning, JobState::kFailed, message).ok()) {
          JobChannel channel(store_, hub_, job.id, {});
          channel.state(JobState::kRunning, JobState::kFailed, message);
          channel.flush();
          hub_.close(job.id);
        }
      }
      continue;
    }
    std::unique_lock lock(mutex_);
    wake_.wait_for(lock, options_.poll_interval, [&] { return stopping_ || wakeups_ != seen; });
  }
}

void WorkerPool::run_job(const JobRecord& job) {
  const std::string& id = job.id;
  auto dir = store_.job_dir(id);
  JobChannel channel(store_, hub_, id, dir.ok() ? *dir / kJobLogName : fs::path{});
  const auto finish = [&](JobState to, const std::string& message) {
    // A failure is the operator's business too: the server log names the job and the reason,
    // and a full disk (the engine's "No space left on device", the store's "is full") says so.
    if (to == JobState::kFailed) {
      const bool disk = message.find("No space left on device") != std::string::npos ||
                        message.find(" is full") != std::string::npos;
      spdlog::error("event={} job={} error=\"{}\"", disk ? "disk_full" : "job_failed", id, message);
    }
    // Every frame and progress update is stored while the job is still RUNNING.
    channel.flush();
    if (auto t = store_.transition(id, JobState::kRunning, to, message); !t.ok()) {
      channel.note(v1::LOG_LEVEL_ERROR, "state not stored: " + t.error().to_string());
      return;
    }
    channel.state(JobState::kRunning, to, message);
    channel.flush();
    hub_.close(id);
  };

  const bool resumed = job.attempts > 1;
  const std::string attempt = "attempt " + std::to_string(job.attempts);
  std::error_code ec;
  const fs::path checkpoint = dir.ok() ? *dir / kJobCheckpointName : fs::path{};
  const bool restart = dir.ok() && fs::exists(checkpoint, ec);
  if (resumed) channel.state(JobState::kRunning, JobState::kQueued, "requeued after a restart");
  channel.state(JobState::kQueued, JobState::kRunning,
                restart   ? "resumed from its checkpoint (" + attempt + ")"
                : resumed ? "started again from the beginning, no checkpoint (" + attempt + ")"
                          : "claimed by a worker");
  if (!dir.ok()) {
    finish(JobState::kFailed, "the job directory is not available: " + dir.error().to_string());
    return;
  }

  auto prepared = prepare_job(store_, job, options_.checkpoint_interval_override);
  if (!prepared.ok()) {
    finish(JobState::kFailed, prepared.error().message);
    return;
  }
  if (!prepared->case_written)
    channel.log("warning: " + (*dir / kJobCaseName).string() + " could not be written");
  const params::CaseParams& params = prepared->params;

  std::stop_token token;
  {
    std::lock_guard lock(mutex_);
    token = cancels_.add(id);
    active_.insert(id);
    if (draining_) cancels_.request_stop(id);
  }
  // A cancel that came between the claim and the registration found no token to stop.
  if (auto now = store_.get(job.owner, id); now.ok() && now->cancel_requested)
    cancels_.request_stop(id);
  channel.on_disk_full([this, id] {
    std::lock_guard lock(mutex_);
    cancels_.request_stop(id);
  });

  const EarlierRuns earlier = resumed ? scan_earlier_runs(store_, id) : EarlierRuns{};
  JobObserver observer(channel, earlier);
  sim::RunOptions run_options;
  run_options.output_dir = *dir;
  run_options.threads = threads_per_job_;
  run_options.restart_from = prepared->restart_from.value_or(fs::path{});
  run_options.case_json = prepared->case_json;
  run_options.start_state = prepared->start_state.value_or(fs::path{});
  run_options.start_state_source = prepared->start_state_source;
  channel.log("running on " + std::to_string(threads_per_job_) + " engine thread" +
              (threads_per_job_ == 1 ? "" : "s"));
  auto summary = sim::run(params, run_options, observer, token);
  observer.flush();
  {
    std::lock_guard lock(mutex_);
    cancels_.remove(id);
    active_.erase(id);
  }

  const std::string disk = "the disk of the data directory " + store_.data_dir().string() +
                           " is full: the job's results could not be stored";
  if (!summary.ok()) {
    finish(JobState::kFailed,
           (channel.found_disk_full() ? disk + "; " : std::string()) + summary.error().to_string());
    return;
  }
  const std::string where = run_end_text(*summary);
  if (channel.found_disk_full() && summary->status != sim::RunStatus::kCompleted) {
    finish(JobState::kFailed, disk + " (stopped at " + where + ")");
    return;
  }
  if (summary->status == sim::RunStatus::kCompleted) {
    if (summary->wall_seconds > 0.0 && summary->particle_steps > 0)
      throughput_.add(static_cast<double>(summary->particle_steps) / summary->wall_seconds);
    if (!restart && options_.on_completed) options_.on_completed(params, *summary);
    finish(JobState::kSucceeded, "finished at " + where);
    return;
  }
  auto now = store_.get(job.owner, id);
  if (now.ok() && now->cancel_requested) {
    finish(JobState::kCancelled, now->message.empty() ? "cancelled at " + where : now->message);
    return;
  }
  // A shutdown: the job stays RUNNING, and the next start resumes it from its checkpoint.
  channel.log("stopped for a server shutdown at " + where + "; resumes from its checkpoint");
}

}  // namespace hotbed::server
