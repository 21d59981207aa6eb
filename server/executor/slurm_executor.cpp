#include "server/executor/slurm_executor.h"

#include <spdlog/spdlog.h>
#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <system_error>

#include "hotbed/core/random_token.h"
#include "hotbed/core/sha256.h"
#include "server/events/job_transition.h"
#include "server/worker/job_observer.h"
#include "server/worker/job_preparation.h"

namespace hotbed::server {

namespace {

namespace fs = std::filesystem;

/// How long sbatch is left alone after the controller could not be reached.
constexpr auto kUnreachableBackoff = std::chrono::seconds(10);
/// Polls in a row that must miss a Slurm job before it counts as gone (a listing can race a
/// submit).
constexpr int kMissingPollsForGone = 2;

// Writes `text` to `file` with `mode`, replacing it; false on failure.
bool write_private(const fs::path& file, const std::string& text, mode_t mode) {
  std::error_code ec;
  fs::remove(file, ec);
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out << text;
    if (!out) return false;
  }
  return chmod(file.c_str(), mode) == 0;
}

// The last lines of a Slurm job's output, for a failure message.
std::string output_tail(const fs::path& file, std::size_t lines) {
  std::ifstream in(file);
  std::vector<std::string> kept;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    kept.push_back(line);
    if (kept.size() > lines) kept.erase(kept.begin());
  }
  std::string text;
  for (const std::string& l : kept) text += (text.empty() ? "" : " | ") + l;
  return text;
}

}  // namespace

SlurmExecutor::SlurmExecutor(JobStore& store, StreamHub& hub, CancelRegistry& cancels,
                             SlurmOptions options)
    : store_(store), hub_(hub), cancels_(cancels), options_(std::move(options)) {
  if (options_.threads_per_job < 1) options_.threads_per_job = 1;
}

SlurmExecutor::~SlurmExecutor() { stop(); }

CommandResult SlurmExecutor::slurm(const std::vector<std::string>& command) {
  return run_command(command, kCommandLimit);
}

Status SlurmExecutor::recover() {
  auto running = store_.running_jobs();
  if (!running) return Error{running.error().to_string()};
  const CommandResult listing = slurm(squeue_command(options_));
  const std::vector<QueueEntry> queue =
      listing.ok() ? parse_squeue(listing.out) : std::vector<QueueEntry>{};
  for (const JobRecord& job : *running) {
    if (!job.placement.executor_job_id.empty()) {
      track(job, job.placement.executor_job_id);
      spdlog::info("event=reattached job={} slurm_job={}", job.id, job.placement.executor_job_id);
      continue;
    }
    // The previous server stopped between the claim and recording the Slurm job: a Slurm job
    // of that name, if any, holds no token of the store's and is cancelled; the job resumes.
    for (const QueueEntry& e : queue)
      if (e.name == slurm_job_name(job.id) && !slurm_state_ended(e.state))
        slurm(scancel_command(options_, e.slurm_id));
    if (job.cancel_requested) {
      record_transition(store_, hub_, job.id, JobState::kRunning, JobState::kCancelled,
                        job.message);
    } else {
      record_requeue(store_, hub_, job.id,
                     "requeued: the server stopped before its Slurm job was recorded");
      spdlog::info("event=requeued job={}", job.id);
    }
  }
  return {};
}

void SlurmExecutor::start() {
  std::lock_guard lock(mutex_);
  if (thread_.joinable()) return;
  stopping_ = false;
  thread_ = std::thread([this] { loop(); });
  spdlog::info("event=slurm_executor_started partition={} threads_per_job={} report_to={}",
               options_.partition.empty() ? "(default)" : options_.partition,
               options_.threads_per_job, options_.report_address);
}

void SlurmExecutor::notify() {
  {
    std::lock_guard lock(mutex_);
    woken_ = true;
  }
  wake_.notify_all();
}

void SlurmExecutor::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  // Only this thread is left: what the loop tracked is let go; Slurm keeps the jobs.
  while (!tracked_.empty()) forget(tracked_.begin()->first);
}

void SlurmExecutor::loop() {
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
      woken_ = false;
    }
    submit_queued();
    send_cancels();
    poll();
    std::unique_lock lock(mutex_);
    wake_.wait_for(lock, options_.poll_interval,
                   [&] { return stopping_ || woken_ || !cancel_asked_.empty(); });
  }
}

void SlurmExecutor::submit_queued() {
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
    }
    if (std::chrono::steady_clock::now() < submit_after_) return;
    auto claimed = store_.next_queued();
    if (!claimed) {
      spdlog::error("event=claim_failed error=\"{}\"", claimed.error().to_string());
      return;
    }
    if (!claimed->has_value()) return;
    launch(**claimed);
  }
}

void SlurmExecutor::launch(const JobRecord& job) {
  const std::string& id = job.id;
  const std::string attempt = "attempt " + std::to_string(job.attempts);
  const auto fail = [&](const std::string& message) {
    spdlog::error("event=job_failed job={} error=\"{}\"", id, message);
    record_state_event(store_, hub_, id, JobState::kQueued, JobState::kRunning,
                       "claimed for Slurm (" + attempt + ")");
    record_transition(store_, hub_, id, JobState::kRunning, JobState::kFailed, message);
  };
  auto prepared = prepare_job(store_, job, std::nullopt);
  if (!prepared) return fail(prepared.error().message);
  if (!prepared->case_written)
    return fail("the case could not be written to " + (prepared->dir / kJobCaseName).string() +
                ", where the worker on its node reads it");

  const std::string token = random_hex_token();
  WorkerLaunch launch;
  launch.job_id = id;
  launch.attempt = job.attempts;
  launch.job_dir = prepared->dir;
  launch.token_file = prepared->dir / "worker.token";
  launch.start_state = prepared->start_state.value_or(fs::path{});
  launch.start_state_source = prepared->start_state_source;
  if (job.attempts > 1) {
    const EarlierRuns earlier = scan_earlier_runs(store_, id);
    launch.skip_frames_through = earlier.last_frame_step;
    launch.earlier_wall_seconds = earlier.wall_seconds;
  }
  const fs::path script = prepared->dir / ("slurm-attempt-" + std::to_string(job.attempts) + ".sh");
  if (!write_private(launch.token_file, token + "\n", 0600) ||
      !write_private(script, batch_script(options_, launch), 0700))
    return fail("the worker token and batch script could not be written to " +
                prepared->dir.string());

  const CommandResult submitted = slurm(sbatch_command(options_, launch, script));
  const auto slurm_id = submitted.ok() ? parse_sbatch_job_id(submitted.out) : std::nullopt;
  if (!slurm_id) {
    if (is_transient_slurm_error(submitted.err) || submitted.timed_out) {
      // The controller is out of reach: the job waits in the queue, and sbatch rests a while.
      spdlog::warn("event=sbatch_unreachable job={} error=\"{}\"", id,
                   submitted.describe("sbatch"));
      record_requeue(store_, hub_, id, "waiting: " + submitted.describe("sbatch"));
      submit_after_ = std::chrono::steady_clock::now() + kUnreachableBackoff;
      return;
    }
    return fail("sbatch refused the job: " + submitted.describe("sbatch"));
  }
  if (auto placed = store_.place(id, *slurm_id, sha256_hex(token)); !placed) {
    slurm(scancel_command(options_, *slurm_id));
    return fail("the Slurm job " + *slurm_id + " could not be recorded (" +
                placed.error().to_string() + ") and was cancelled");
  }
  record_state_event(store_, hub_, id, JobState::kQueued, JobState::kRunning,
                     "submitted to Slurm as job " + *slurm_id + " (" + attempt +
                         (prepared->restart_from ? ", resumes from its checkpoint)" : ")"));
  spdlog::info("event=submitted job={} slurm_job={} attempt={}", id, *slurm_id, job.attempts);
  track(job, *slurm_id);
  // A cancel that came between the claim and the registration found nothing to stop.
  if (auto now = store_.find(id); now && now->cancel_requested) cancels_.request_stop(id);
}

void SlurmExecutor::track(const JobRecord& job, const std::string& slurm_id) {
  Tracked t;
  t.owner = job.owner;
  t.slurm_id = slurm_id;
  t.node = job.placement.node;
  t.step_at_launch = job.progress.step;
  const std::stop_token token = cancels_.add(job.id);
  std::function<void()> asked = [this, id = job.id] {
    {
      std::lock_guard lock(mutex_);
      cancel_asked_.insert(id);
    }
    wake_.notify_all();
  };
  auto& slot = tracked_[job.id];
  slot = std::move(t);
  slot.on_cancel = std::make_unique<std::stop_callback<std::function<void()>>>(token, asked);
  if (job.cancel_requested) cancels_.request_stop(job.id);
}

void SlurmExecutor::forget(const std::string& id) {
  auto it = tracked_.find(id);
  if (it == tracked_.end()) return;
  it->second.on_cancel.reset();  // first: the callback refers to this executor
  cancels_.remove(id);
  tracked_.erase(it);
}

void SlurmExecutor::send_cancels() {
  std::set<std::string> asked;
  {
    std::lock_guard lock(mutex_);
    asked.swap(cancel_asked_);
  }
  for (const std::string& id : asked) {
    auto it = tracked_.find(id);
    if (it == tracked_.end() || it->second.cancel_sent) continue;
    const CommandResult r = slurm(scancel_command(options_, it->second.slurm_id));
    if (!r.ok()) {
      spdlog::warn("event=scancel_failed job={} slurm_job={} error=\"{}\"", id, it->second.slurm_id,
                   r.describe("scancel"));
      std::lock_guard lock(mutex_);
      cancel_asked_.insert(id);  // tried again at the next poll
      continue;
    }
    it->second.cancel_sent = true;
    spdlog::info("event=scancel job={} slurm_job={}", id, it->second.slurm_id);
  }
}

void SlurmExecutor::poll() {
  if (tracked_.empty()) return;
  const CommandResult listing = slurm(squeue_command(options_));
  if (!listing.ok()) {
    spdlog::warn("event=squeue_failed error=\"{}\"", listing.describe("squeue"));
    return;
  }
  std::map<std::string, QueueEntry> by_slurm_id;
  for (QueueEntry& e : parse_squeue(listing.out)) by_slurm_id[e.slurm_id] = std::move(e);

  std::vector<std::string> ids;
  for (const auto& [id, t] : tracked_) ids.push_back(id);
  for (const std::string& id : ids) {
    Tracked& t = tracked_.at(id);
    const auto entry = by_slurm_id.find(t.slurm_id);
    const bool listed = entry != by_slurm_id.end();
    const bool alive = listed && !slurm_state_ended(entry->second.state);
    auto job = store_.find(id);
    if (!job || is_terminal(job->state)) {
      // Ended through its worker's report, or deleted: a Slurm job still there goes too.
      if (alive && (!job || job->state == JobState::kCancelled) && !t.cancel_sent)
        slurm(scancel_command(options_, t.slurm_id));
      forget(id);
      continue;
    }
    if (alive) {
      t.missing_polls = 0;
      if (!entry->second.node.empty() && entry->second.node != t.node) {
        t.node = entry->second.node;
        (void)store_.set_node(id, t.node);
      }
      continue;
    }
    if (!listed && ++t.missing_polls < kMissingPollsForGone) continue;
    lost(id, *job, listed ? "ended " + entry->second.state : "left the Slurm queue");
  }
}

void SlurmExecutor::lost(const std::string& id, const JobRecord& job, const std::string& how) {
  const Tracked& t = tracked_.at(id);
  const std::string slurm_job = "Slurm job " + t.slurm_id;
  const fs::path output = store_.data_dir() / "jobs" / id / ("slurm-" + t.slurm_id + ".out");
  if (job.cancel_requested) {
    record_transition(store_, hub_, id, JobState::kRunning, JobState::kCancelled,
                      job.message.empty() ? slurm_job + " " + how : job.message);
    forget(id);
    return;
  }
  int& failures = failed_attempts_[id];
  failures = job.progress.step > t.step_at_launch ? 0 : failures + 1;
  if (failures >= options_.max_failed_attempts) {
    const std::string tail = output_tail(output, 3);
    const std::string message = slurm_job + " " + how + " without a word from its worker, " +
                                std::to_string(failures) + " attempts in a row without " +
                                "progress; see " + output.string() +
                                (tail.empty() ? "" : " (" + tail + ")");
    spdlog::error("event=job_failed job={} error=\"{}\"", id, message);
    record_transition(store_, hub_, id, JobState::kRunning, JobState::kFailed, message);
    failed_attempts_.erase(id);
  } else {
    spdlog::warn("event=requeued job={} slurm_job={} reason=\"{}\"", id, t.slurm_id, how);
    record_requeue(store_, hub_, id,
                   "requeued: " + slurm_job + " " + how +
                       " before the run ended; it resumes from its checkpoint");
    notify();
  }
  forget(id);
}

}  // namespace hotbed::server
