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

#include "hotbed/case/case_json.h"
#include "hotbed/case/case_loader.h"
#include "hotbed/case/to_params.h"
#include "hotbed/sim/run.h"
#include "hotbed/stats/frame_stats.h"
#include "server/worker/event_writer.h"
#include "server/worker/job_events.h"

namespace hotbed::server {

namespace {

namespace fs = std::filesystem;

constexpr const char* kCheckpointName = "checkpoint.h5";
constexpr const char* kCaseName = "case.json";
constexpr const char* kLogName = "log.txt";
/// Least wall-clock time between two progress writes of a job (every frame is an event anyway).
constexpr auto kProgressEvery = std::chrono::milliseconds(200);
/// Events read per call when a resumed job looks for its last stored frame.
constexpr int kScanPage = 1000;

// Now as "2026-12-12T11:30:00.123Z".
std::string utc_now_text() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[64];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(ms));
  return text;
}

std::string_view level_name(v1::LogLevel level) {
  switch (level) {
    case v1::LOG_LEVEL_DEBUG:
      return "DEBUG";
    case v1::LOG_LEVEL_WARNING:
      return "WARNING";
    case v1::LOG_LEVEL_ERROR:
      return "ERROR";
    default:
      return "INFO";
  }
}

// "%.6g" of a number, for messages.
std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// Writes `text` to `file` whole; false on any failure.
bool write_file(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  return static_cast<bool>(out);
}

// One job's event channel: queues each event for the job's EventWriter (which stores it and
// publishes it off the engine thread), and mirrors what happens in the job's log.txt. A store
// failure here costs the event, never the run; it is noted in log.txt.
class JobChannel {
 public:
  JobChannel(JobStore& store, StreamHub& hub, std::string id, const fs::path& log_file)
      : writer_(
            store, hub, std::move(id),
            [this](const std::string& what) { note(v1::LOG_LEVEL_ERROR, what); },
            [this] { disk_full(); }) {
    if (!log_file.empty()) log_.open(log_file, std::ios::app);
  }

  /// What to do, once, when the store finds the disk full (stop the run): set before it runs.
  void on_disk_full(std::function<void()> stop) {
    std::lock_guard lock(log_mutex_);
    stop_for_disk_ = std::move(stop);
  }
  /// Whether the store found the disk full while the job ran.
  bool found_disk_full() const { return disk_full_.load(); }

  void emit(std::string_view kind, const v1::JobEvent& event) {
    std::string payload;
    if (!event.SerializeToString(&payload)) {
      note(v1::LOG_LEVEL_ERROR, "an event of kind " + std::string(kind) + " could not be encoded");
      return;
    }
    writer_.emit(std::string(kind), std::move(payload));
  }

  /// Queues a progress update for the store.
  void progress(const JobProgress& p) { writer_.progress(p); }
  /// Waits until every event and progress update so far is stored.
  void flush() { writer_.flush(); }

  /// Each line of `text` as a LogLine event and a line of log.txt.
  void log(std::string_view text) {
    std::size_t begin = 0;
    while (begin <= text.size()) {
      const std::size_t end = std::min(text.find('\n', begin), text.size());
      const std::string_view line = text.substr(begin, end - begin);
      if (!line.empty() || text.empty()) {
        const v1::LogLevel level = log_level_of(line);
        note(level, line);
        emit(kLogEventKind, log_event(level, line));
      }
      begin = end + 1;
    }
  }

  /// A StateChange event, and a line of log.txt.
  void state(std::optional<JobState> from, JobState to, const std::string& message) {
    note(v1::LOG_LEVEL_INFO,
         "state " + std::string(job_state_name(to)) + (message.empty() ? "" : ": " + message));
    emit(kStateEventKind, state_event(from, to, message));
  }

  /// A line of log.txt only; from the engine's thread or the writer's.
  void note(v1::LogLevel level, std::string_view text) {
    std::lock_guard lock(log_mutex_);
    if (!log_.is_open()) return;
    log_ << utc_now_text() << ' ' << level_name(level) << ' ' << text << '\n';
    log_.flush();
  }

 private:
  // A job whose frames and progress cannot be stored is stopped, and then fails naming the
  // disk (the store keeps its reserve for that transition).
  void disk_full() {
    if (disk_full_.exchange(true)) return;
    std::function<void()> stop;
    {
      std::lock_guard lock(log_mutex_);
      stop = stop_for_disk_;
    }
    if (stop) stop();
  }

  std::atomic<bool> disk_full_{false};
  std::function<void()> stop_for_disk_;
  std::mutex log_mutex_;
  std::ofstream log_;
  EventWriter writer_;  ///< last: its thread may call note() until it is joined
};

// What the earlier runs of a resumed job left in its events.
struct EarlierRuns {
  std::int64_t last_frame_step = -1;  ///< step of the last stored frame; -1: none
  double wall_seconds = 0.0;          ///< wall-clock time they spent, as of that frame [s]
};

EarlierRuns scan_events(JobStore& store, const std::string& id) {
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

// Turns what sim::run reports into the job's events and progress. Frames at or before
// `skip_through_step` were stored by an earlier run of the job and are not stored again.
class JobObserver : public sim::Observer {
 public:
  JobObserver(JobChannel& channel, EarlierRuns earlier) : channel_(channel), earlier_(earlier) {}

  void on_frame(const stats::FrameStats& frame, const sim::Progress& progress) override {
    last_ = progress;
    has_progress_ = true;
    flushed_ = false;
    if (frame.step > earlier_.last_frame_step)
      channel_.emit(kFrameEventKind,
                    frame_event(frame, progress_message(progress, earlier_.wall_seconds)));
    const auto now = std::chrono::steady_clock::now();
    if (!progress_written_ || now - last_write_ >= kProgressEvery) write_progress(now);
  }

  void on_log(const std::string& line) override { channel_.log(line); }

  void on_alarm(const sim::Alarm& alarm) override {
    if (alarm.step <= earlier_.last_frame_step) return;  // raised and stored by an earlier run
    channel_.note(v1::LOG_LEVEL_WARNING, "defluidization alarm: " + alarm.message);
    channel_.emit(kAlarmEventKind, alarm_event(alarm));
  }

  /// Stores the latest progress if a frame came after the last write.
  void flush() {
    if (has_progress_ && !flushed_) write_progress(std::chrono::steady_clock::now());
  }

 private:
  void write_progress(std::chrono::steady_clock::time_point now) {
    JobProgress p;
    p.step = last_.step;
    p.total_steps = last_.total_steps;
    p.simulated_time_s = last_.time;
    p.end_time_s = last_.end_time;
    p.particle_steps_per_s = last_.particle_steps_per_second;
    channel_.progress(p);
    last_write_ = now;
    progress_written_ = true;
    flushed_ = true;
  }

  JobChannel& channel_;
  EarlierRuns earlier_;
  sim::Progress last_;
  bool has_progress_ = false;
  bool progress_written_ = false;
  bool flushed_ = true;
  std::chrono::steady_clock::time_point last_write_;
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

double WorkerPool::particle_steps_per_second() const {
  std::lock_guard lock(mutex_);
  return throughput_;
}

void WorkerPool::record_throughput(double particle_steps_per_second) {
  std::lock_guard lock(mutex_);
  throughput_ = throughput_ == 0.0 ? particle_steps_per_second
                                   : kThroughputWeight * particle_steps_per_second +
                                         (1.0 - kThroughputWeight) * throughput_;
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

Result<fs::path> WorkerPool::start_state_of(const std::string& source, const std::string& owner) {
  auto record = store_.get(owner, source);
  if (!record.ok())
    return Error{"start_state.job_id: job " + source + " is gone (" + record.error().to_string() +
                 "), so this job has no start state"};
  if (record->state != JobState::kSucceeded)
    return Error{"start_state.job_id: job " + source + " ended " +
                 std::string(job_state_name(record->state)) +
                 (record->error.empty() ? std::string() : " (" + record->error + ")") +
                 ", so it left no final state to start from"};
  auto dir = store_.job_dir(source);
  if (!dir.ok()) return Error{"start_state.job_id: " + dir.error().to_string()};
  std::error_code ec;
  const fs::path checkpoint = *dir / kCheckpointName;
  if (!fs::exists(checkpoint, ec))
    return Error{"start_state.job_id: job " + source + " has no " + checkpoint.string()};
  return checkpoint;
}

void WorkerPool::run_job(const JobRecord& job) {
  const std::string& id = job.id;
  auto dir = store_.job_dir(id);
  JobChannel channel(store_, hub_, id, dir.ok() ? *dir / kLogName : fs::path{});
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
  const fs::path checkpoint = dir.ok() ? *dir / kCheckpointName : fs::path{};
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

  auto spec = casefile::parse_case(job.case_json, casefile::CaseFormat::kJson, "case_json");
  if (!spec.ok()) {
    write_file(*dir / kCaseName, job.case_json);
    finish(JobState::kFailed, spec.error().to_string());
    return;
  }
  auto params = casefile::to_params(*spec, *dir);
  if (!params.ok()) {
    write_file(*dir / kCaseName, job.case_json);
    finish(JobState::kFailed, params.error().to_string());
    return;
  }
  if (options_.checkpoint_interval_override)
    params->output.checkpoint_interval = *options_.checkpoint_interval_override;
  const std::string case_json = casefile::case_to_json(*spec);
  if (!write_file(*dir / kCaseName, case_json))
    channel.log("warning: " + (*dir / kCaseName).string() + " could not be written");

  // The start state is resolved before the job registers for cancels: a job without one
  // fails here and has nothing to unregister.
  std::optional<fs::path> start_state;
  if (!restart && !params->start_state.job_id.empty()) {
    auto from = start_state_of(params->start_state.job_id, job.owner);
    if (!from.ok()) {
      finish(JobState::kFailed, from.error().message);
      return;
    }
    start_state = *from;
  }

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

  const EarlierRuns earlier = resumed ? scan_events(store_, id) : EarlierRuns{};
  JobObserver observer(channel, earlier);
  sim::RunOptions run_options;
  run_options.output_dir = *dir;
  run_options.threads = threads_per_job_;
  run_options.restart_from = restart ? checkpoint : fs::path{};
  run_options.case_json = case_json;
  if (start_state) {
    run_options.start_state = *start_state;
    run_options.start_state_source = "job " + params->start_state.job_id;
  }
  channel.log("running on " + std::to_string(threads_per_job_) + " engine thread" +
              (threads_per_job_ == 1 ? "" : "s"));
  auto summary = sim::run(*params, run_options, observer, token);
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
  const std::string where =
      "t = " + number(summary->time) + " s after " + std::to_string(summary->steps) + " steps";
  if (channel.found_disk_full() && summary->status != sim::RunStatus::kCompleted) {
    finish(JobState::kFailed, disk + " (stopped at " + where + ")");
    return;
  }
  if (summary->status == sim::RunStatus::kCompleted) {
    if (summary->wall_seconds > 0.0 && summary->particle_steps > 0)
      record_throughput(static_cast<double>(summary->particle_steps) / summary->wall_seconds);
    if (!restart && options_.on_completed) options_.on_completed(*params, *summary);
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
