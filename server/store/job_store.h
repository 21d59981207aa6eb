#pragma once
// The durable job store of hotbed-server (DESIGN.md §5): jobs and their numbered events in
// SQLite (DIR/hotbed.db, WAL mode), each job's files in DIR/jobs/<id>/. Every write is one
// transaction, so a crash at any point leaves the jobs as of the last completed call; a job
// once submitted is never lost. Jobs belong to the identity that submitted them: calls that
// take an owner treat other owners' jobs as absent. Calls without an owner (transition,
// progress, events) are for the workers and the stream hub, which got the id from an owned
// call or from the queue. One store per data directory per server: requeue_running() assumes
// no other live server runs jobs from the same file (several servers share PostgreSQL, §7).
//
// A JobStore is safe to use from several threads; several stores (or processes) on one file
// are safe too, writers waiting for one another up to a busy timeout.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hotbed/core/job_id.h"
#include "server/queue/job_state.h"
#include "server/store/disk_reserve.h"
#include "server/store/store_error.h"

namespace hotbed::server {

/// Free-form key → value tags chosen by the submitter (filterable in list()).
using Labels = std::map<std::string, std::string>;

/// What a client submits.
struct SubmitSpec {
  std::string request_id;  ///< idempotency key chosen by the client; empty: always a new job
  std::string owner;       ///< the authenticated identity; required
  std::string name;        ///< display name; may be empty
  Labels labels;           ///< keys non-empty
  /// The case as canonical JSON (the service serializes the CaseSpec deterministically): two
  /// submits carry the same case exactly when these bytes are equal.
  std::string case_json;
  /// The job whose final state this one starts from (start_state.job_id); empty: none. The
  /// queue holds this job back while that one is QUEUED or RUNNING.
  std::string start_job_id;
};

/// Where a running job stands; written by its worker after each stats frame.
struct JobProgress {
  std::int64_t step = 0;              ///< DEM steps done
  std::int64_t total_steps = 0;       ///< DEM steps of the whole case
  double simulated_time_s = 0.0;      ///< [s]
  double end_time_s = 0.0;            ///< [s]
  double particle_steps_per_s = 0.0;  ///< the engine's throughput so far in this attempt
};

/// One numbered event of a job (a stats frame, a state change, a log line, …).
struct JobEvent {
  std::string job_id;
  std::int64_t seq = 0;      ///< 1, 2, 3, … per job, without gaps
  std::string kind;          ///< chosen by the writer, e.g. "frame", "state", "log"
  std::string payload;       ///< opaque bytes (a serialized proto message)
  std::int64_t time_ms = 0;  ///< unix time [ms]
};

/// Where an executor other than the in-process workers placed a RUNNING job (server/executor/);
/// empty for jobs run in the server's own process, and again at each new attempt.
struct Placement {
  std::string executor_job_id;  ///< e.g. the Slurm job id
  std::string node;             ///< the node the job runs on, once known
};

/// What a job's remote worker authenticates and numbers its reports with.
struct WorkerCredentials {
  std::string token_sha256;       ///< SHA-256 of the attempt's worker token; empty: none issued
  int attempt = 0;                ///< the job's current attempt (JobRecord::attempts)
  std::int64_t reported_seq = 0;  ///< the last of the attempt's worker-numbered events stored
  JobState state = JobState::kQueued;
};

/// One event as a remote worker reports it; stored with the job's next seq.
struct ReportedEvent {
  std::string kind;
  std::string payload;
};

/// What append_reported() did.
struct ReportedAppend {
  std::int64_t acknowledged_seq = 0;  ///< the worker's events up to here are stored
  std::vector<JobEvent> stored;       ///< the events stored by this call, with their job seq
};

/// One job as stored.
struct JobRecord {
  std::string id;  ///< "j-" and 16 random lowercase hex digits
  std::string request_id;
  std::string owner;
  std::string name;
  Labels labels;
  JobState state = JobState::kQueued;
  std::string case_json;                   ///< empty in list() results (get() returns it)
  std::string case_hash;                   ///< SHA-256 of case_json, 64 hex digits
  std::int64_t created_ms = 0;             ///< unix time [ms]
  std::optional<std::int64_t> started_ms;  ///< first claim by a worker, unix time [ms]
  std::optional<std::int64_t> ended_ms;    ///< entry into a terminal state, unix time [ms]
  std::string message;                     ///< reason given with the latest state change
  std::string error;                       ///< why it FAILED; empty otherwise
  JobProgress progress;
  int attempts = 0;               ///< times a worker claimed it (> 1 after crash recovery)
  bool cancel_requested = false;  ///< cancel() was called while it was RUNNING
  Placement placement;            ///< where an executor placed it (current attempt)
};

/// Which of an owner's jobs list() returns.
struct ListFilter {
  std::optional<JobState> state;  ///< only jobs in this state; nullopt: any
  Labels labels;                  ///< only jobs carrying every one of these key/value pairs
};

/// One page of list(), oldest job first.
struct JobPage {
  std::vector<JobRecord> jobs;
  std::string next_page_token;  ///< pass to list() for the next page; empty on the last page
};

class JobStore {
 public:
  static constexpr int kDefaultPageSize = 50;   ///< list() page size when asked for 0
  static constexpr int kMaxPageSize = 1000;     ///< larger page sizes are served this many
  static constexpr int kBusyTimeoutMs = 10000;  ///< how long a writer waits for another

  /// Opens DIR/hotbed.db (creating DIR, DIR/jobs and the database as needed), switches it to
  /// WAL mode and brings its schema up to date.
  static StoreResult<std::unique_ptr<JobStore>> open(const std::filesystem::path& data_dir);

  ~JobStore();
  JobStore(const JobStore&) = delete;
  JobStore& operator=(const JobStore&) = delete;

  /// The data directory given to open().
  const std::filesystem::path& data_dir() const;

  /// The room held in reserve on the data directory's disk (disk_reserve.h).
  DiskReserve& disk_reserve();

  /// The schema version the database is at (the latest this build knows, once open).
  StoreResult<int> schema_version();

  /// Stores a new QUEUED job. Idempotent: the owner's earlier job with the same non-empty
  /// request_id is returned when its case_hash matches, ALREADY_EXISTS when it does not.
  StoreResult<JobRecord> submit(const SubmitSpec& spec);

  /// The owner's job `id`; NOT_FOUND when absent or owned by anyone else.
  StoreResult<JobRecord> get(const std::string& owner, const std::string& id);

  /// Job `id` whoever owns it; NOT_FOUND when absent. For executors and the reports of their
  /// workers, which know the id from the queue.
  StoreResult<JobRecord> find(const std::string& id);

  /// The owner's jobs matching `filter`, oldest first, `page_size` at a time (0: the
  /// default; above kMaxPageSize: kMaxPageSize). `page_token` is empty for the first page,
  /// then the previous page's next_page_token; jobs submitted meanwhile appear at the end.
  StoreResult<JobPage> list(const std::string& owner, const ListFilter& filter, int page_size,
                            const std::string& page_token);

  /// The owner's request to cancel: a QUEUED job becomes CANCELLED at once; a RUNNING job
  /// gets cancel_requested and stays RUNNING until its worker stops (the caller signals it
  /// through the CancelRegistry); a finished job is FAILED_PRECONDITION.
  StoreResult<JobRecord> cancel(const std::string& owner, const std::string& id,
                                const std::string& message);

  /// Deletes the owner's job, its events and its directory DIR/jobs/<id>/. A RUNNING job is
  /// FAILED_PRECONDITION (cancel it and let it end first).
  StoreStatus remove(const std::string& owner, const std::string& id);

  /// Moves job `id` from `from` to `to` if it is in `from` and allowed(from, to); otherwise
  /// FAILED_PRECONDITION naming both states. `message` becomes the record's message, and its
  /// error when `to` is FAILED. Returns the updated record.
  StoreResult<JobRecord> transition(const std::string& id, JobState from, JobState to,
                                    const std::string& message);

  /// Claims the oldest QUEUED job for a worker (passing over those whose start job is still
  /// QUEUED or RUNNING): marks it RUNNING (attempts + 1) in one
  /// immediate transaction, so no two callers, on any handle, ever claim the same job.
  /// nullopt when the queue is empty.
  StoreResult<std::optional<JobRecord>> next_queued();

  /// Crash recovery, once at startup before any worker runs: every RUNNING job goes back to
  /// QUEUED (and is returned, to resume from its checkpoint in its directory), except those
  /// whose cancel was requested, which become CANCELLED.
  StoreResult<std::vector<JobRecord>> requeue_running();

  /// Records a RUNNING job's progress; FAILED_PRECONDITION in any other state.
  StoreStatus update_progress(const std::string& id, const JobProgress& progress);

  /// Appends an event to job `id` and returns its seq: one more than the job's last, starting
  /// at 1, assigned in the same transaction as the insert.
  StoreResult<std::int64_t> append_event(const std::string& id, const std::string& kind,
                                         std::string_view payload);

  /// Job `id`'s events with seq >= from_seq, in order, at most `limit` (> 0) of them. A
  /// watcher that has seen up to seq n resumes with from_seq = n + 1.
  StoreResult<std::vector<JobEvent>> events(const std::string& id, std::int64_t from_seq,
                                            int limit);

  /// Where QUEUED job `id` stands in the queue that all owners share: 1 for the next job to
  /// start, 2 for the one after it, …; 0 when the job is not QUEUED (or absent).
  StoreResult<std::int64_t> queue_position(const std::string& id);

  /// How many jobs are in each state, all owners together; every state is present.
  StoreResult<std::map<JobState, std::int64_t>> count_by_state();

  /// DIR/jobs/<id>/, created if missing. The id must have the form of a job id.
  StoreResult<std::filesystem::path> job_dir(const std::string& id);

  /// Every RUNNING job, all owners, oldest first (for an executor that reattaches at startup).
  StoreResult<std::vector<JobRecord>> running_jobs();

  /// Puts RUNNING job `id` back in the queue because its executor lost it without an outcome
  /// (the Slurm job ended, its worker died): the next claim resumes it from its checkpoint.
  /// Only executors call this; FAILED_PRECONDITION when the job is not RUNNING.
  StoreResult<JobRecord> requeue(const std::string& id, const std::string& message);

  /// Records where RUNNING job `id`'s current attempt was placed and the SHA-256 of the token
  /// its worker reports with.
  StoreStatus place(const std::string& id, const std::string& executor_job_id,
                    const std::string& worker_token_sha256);

  /// Records the node job `id` runs on.
  StoreStatus set_node(const std::string& id, const std::string& node);

  /// The token hash, attempt and reported events of job `id`'s remote worker.
  StoreResult<WorkerCredentials> worker_credentials(const std::string& id);

  /// Appends the events a remote worker numbered first_seq, first_seq + 1, … for `attempt`,
  /// skipping those already stored (a batch sent again after a lost acknowledgement), in one
  /// transaction with the new acknowledged count: no event is stored twice and, because a
  /// batch may not start past the next expected number, none is left out. FAILED_PRECONDITION
  /// when the job is not RUNNING, is at another attempt, or the batch would leave a gap.
  StoreResult<ReportedAppend> append_reported(const std::string& id, int attempt,
                                              std::int64_t first_seq,
                                              const std::vector<ReportedEvent>& events);

  /// Deletes job directories without a job (left when a crash hit remove() between the
  /// database and the files); returns how many. For startup, next to requeue_running().
  StoreResult<int> remove_orphan_dirs();

 private:
  struct Impl;
  explicit JobStore(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Whether `id` has the form of a job id ("j-" and 16 lowercase hex digits).
using hotbed::is_job_id;

}  // namespace hotbed::server
