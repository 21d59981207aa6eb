// JobStore: opening the database, and the jobs themselves from submit to removal (the queue's
// claims, transitions, progress, listing). Events, job directories and the reports of remote
// workers are in job_events_store.cpp, job_dirs.cpp and worker_reports.cpp.

#include "server/store/job_store.h"

#include <SQLiteCpp/SQLiteCpp.h>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <system_error>
#include <utility>

#include "hotbed/core/sha256.h"
#include "server/store/job_store_impl.h"
#include "server/store/store_schema.h"

namespace hotbed::server {

using store_detail::check_job_id;
using store_detail::check_labels;
using store_detail::check_length;
using store_detail::check_owned_call;
using store_detail::check_owner;
using store_detail::decode_page_token;
using store_detail::encode_page_token;
using store_detail::internal;
using store_detail::invalid;
using store_detail::job_columns;
using store_detail::kJobColumnCount;
using store_detail::labels_to_json;
using store_detail::not_found;
using store_detail::now_ms;
using store_detail::precondition;
using store_detail::shown;
using store_detail::state_text;

JobStore::JobStore(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
JobStore::~JobStore() = default;

const std::filesystem::path& JobStore::data_dir() const { return impl_->data_dir; }

DiskReserve& JobStore::disk_reserve() { return impl_->reserve; }

StoreResult<std::unique_ptr<JobStore>> JobStore::open(const std::filesystem::path& data_dir) {
  if (data_dir.empty()) return invalid({{"data_dir", "must not be empty, got \"\""}});
  std::error_code ec;
  std::filesystem::create_directories(data_dir / "jobs", ec);
  if (ec) {
    return internal("open",
                    "cannot create " + shown((data_dir / "jobs").string()) + ": " + ec.message());
  }
  try {
    auto impl = std::make_unique<Impl>(data_dir);
    const std::string mode = impl->db.execAndGet("PRAGMA journal_mode = WAL").getString();
    if (mode != "wal") {
      return internal("open", "cannot switch " + shown((data_dir / "hotbed.db").string()) +
                                  " to WAL mode (journal_mode is " + mode + ")");
    }
    // FULL: a commit is on disk before submit() returns, so an acknowledged job survives a
    // power cut, not only a crash of the process.
    impl->db.exec("PRAGMA synchronous = FULL");
    impl->db.exec("PRAGMA foreign_keys = ON");
    store_detail::migrate_to_latest(impl->db);
    return std::unique_ptr<JobStore>(new JobStore(std::move(impl)));
  } catch (const std::exception& e) {
    return internal("open " + shown((data_dir / "hotbed.db").string()), e.what());
  }
}

StoreResult<int> JobStore::schema_version() {
  return impl_->guarded("schema_version", [&]() -> StoreResult<int> {
    return impl_->db.execAndGet("SELECT COALESCE(MAX(version), 0) FROM schema_version").getInt();
  });
}

StoreResult<JobRecord> JobStore::submit(const SubmitSpec& spec) {
  return impl_->guarded("submit", [&]() -> StoreResult<JobRecord> {
    std::vector<FieldError> errors;
    check_owner(errors, spec.owner);
    check_length(errors, "request_id", spec.request_id);
    check_length(errors, "name", spec.name);
    check_labels(errors, "labels", spec.labels);
    if (spec.case_json.empty()) {
      errors.push_back({"case_json", "must not be empty, got \"\""});
    } else {
      SQLite::Statement q(impl_->db,
                          "SELECT CASE WHEN json_valid(?1) THEN json_type(?1) ELSE '' END");
      q.bindNoCopy(1, spec.case_json);
      q.executeStep();
      const std::string type = q.getColumn(0).getString();
      if (type.empty()) {
        errors.push_back({"case_json", "must be valid JSON, got " + shown(spec.case_json)});
      } else if (type != "object") {
        errors.push_back(
            {"case_json", "must be a JSON object, got " + type + " " + shown(spec.case_json)});
      }
    }
    if (!errors.empty()) return invalid(std::move(errors));

    const std::string hash = sha256_hex(spec.case_json);
    SQLite::Transaction txn(impl_->db, SQLite::TransactionBehavior::IMMEDIATE);
    if (!spec.request_id.empty()) {
      SQLite::Statement q(impl_->db, "SELECT " + job_columns(true) +
                                         " FROM jobs WHERE owner = ? AND request_id = ?");
      q.bind(1, spec.owner);
      q.bind(2, spec.request_id);
      if (q.executeStep()) {
        JobRecord earlier = impl_->read_job(q);
        if (earlier.case_hash == hash) return earlier;
        return StoreError{ErrorCode::kAlreadyExists, "request_id " + shown(spec.request_id) +
                                                         " was already used for job " + earlier.id +
                                                         " with a different case"};
      }
    }
    const std::string id = impl_->new_job_id();
    SQLite::Statement insert(impl_->db, R"sql(
INSERT INTO jobs (id, request_id, owner, name, labels, state, case_json, case_hash, created_ms,
                  start_job_id)
VALUES (?, ?, ?, ?, ?, 'QUEUED', ?, ?, ?, ?))sql");
    insert.bind(1, id);
    insert.bind(2, spec.request_id);
    insert.bind(3, spec.owner);
    insert.bind(4, spec.name);
    insert.bind(5, labels_to_json(spec.labels));
    insert.bindNoCopy(6, spec.case_json);
    insert.bind(7, hash);
    insert.bind(8, now_ms());
    insert.bind(9, spec.start_job_id);
    insert.exec();
    txn.commit();
    return *impl_->find(id);
  });
}

StoreResult<JobRecord> JobStore::get(const std::string& owner, const std::string& id) {
  return impl_->guarded("get", [&]() -> StoreResult<JobRecord> {
    if (auto bad = check_owned_call(owner, id)) return *bad;
    auto job = impl_->find(id, &owner);
    if (!job) return not_found(id);
    return std::move(*job);
  });
}

StoreResult<JobRecord> JobStore::find(const std::string& id) {
  return impl_->guarded("find", [&]() -> StoreResult<JobRecord> {
    std::vector<FieldError> errors;
    check_job_id(errors, id);
    if (!errors.empty()) return invalid(std::move(errors));
    auto job = impl_->find(id);
    if (!job) return not_found(id);
    return *job;
  });
}

StoreResult<JobPage> JobStore::list(const std::string& owner, const ListFilter& filter,
                                    int page_size, const std::string& page_token) {
  return impl_->guarded("list", [&]() -> StoreResult<JobPage> {
    std::vector<FieldError> errors;
    check_owner(errors, owner);
    if (page_size < 0) {
      errors.push_back({"page_size", "must be >= 0, got " + std::to_string(page_size)});
    }
    std::int64_t after = 0;
    if (!page_token.empty()) {
      const auto decoded = decode_page_token(page_token);
      if (decoded) {
        after = *decoded;
      } else {
        errors.push_back(
            {"page_token", "must be a next_page_token of list(), got " + shown(page_token)});
      }
    }
    check_labels(errors, "filter.labels", filter.labels);
    if (!errors.empty()) return invalid(std::move(errors));
    const int size = page_size == 0 ? kDefaultPageSize : std::min(page_size, kMaxPageSize);

    std::string sql =
        "SELECT " + job_columns(false) + ", ord FROM jobs WHERE owner = ? AND ord > ?";
    if (filter.state) sql += " AND state = ?";
    for (std::size_t i = 0; i < filter.labels.size(); ++i) {
      sql +=
          " AND EXISTS (SELECT 1 FROM json_each(jobs.labels) AS l WHERE l.key = ? AND "
          "l.value = ?)";
    }
    sql += " ORDER BY ord LIMIT ?";
    SQLite::Statement q(impl_->db, sql);
    int at = 1;
    q.bind(at++, owner);
    q.bind(at++, after);
    if (filter.state) q.bind(at++, state_text(*filter.state));
    for (const auto& [key, value] : filter.labels) {
      q.bind(at++, key);
      q.bind(at++, value);
    }
    q.bind(at++, size + 1);  // one more than asked tells whether another page follows

    JobPage page;
    std::int64_t last_ord = 0;
    while (q.executeStep()) {
      if (static_cast<int>(page.jobs.size()) == size) {
        page.next_page_token = encode_page_token(last_ord);
        break;
      }
      page.jobs.push_back(impl_->read_job(q));
      last_ord = q.getColumn(kJobColumnCount).getInt64();
    }
    return page;
  });
}

StoreResult<JobRecord> JobStore::cancel(const std::string& owner, const std::string& id,
                                        const std::string& message) {
  return impl_->guarded(
      "cancel",
      [&]() -> StoreResult<JobRecord> {
        if (auto bad = check_owned_call(owner, id)) return *bad;
        SQLite::Transaction txn(impl_->db, SQLite::TransactionBehavior::IMMEDIATE);
        auto job = impl_->find(id, &owner);
        if (!job) return not_found(id);
        switch (job->state) {
          case JobState::kQueued:
            impl_->set_state(id, JobState::kCancelled, message);
            break;
          case JobState::kRunning: {
            SQLite::Statement q(impl_->db,
                                "UPDATE jobs SET cancel_requested = 1, message = ? WHERE id = ?");
            q.bind(1, message);
            q.bind(2, id);
            q.exec();
            break;
          }
          case JobState::kCancelled:
            return std::move(*job);  // a retried cancel is not an error
          case JobState::kSucceeded:
          case JobState::kFailed:
            return precondition("job " + id + " is " + state_text(job->state) +
                                "; only QUEUED or RUNNING jobs can be cancelled");
        }
        txn.commit();
        return *impl_->find(id);
      },
      /*record=*/true);
}

StoreStatus JobStore::remove(const std::string& owner, const std::string& id) {
  return impl_->guarded(
      "remove",
      [&]() -> StoreStatus {
        if (auto bad = check_owned_call(owner, id)) return *bad;
        {
          SQLite::Transaction txn(impl_->db, SQLite::TransactionBehavior::IMMEDIATE);
          auto job = impl_->find(id, &owner);
          if (!job) return not_found(id);
          if (job->state == JobState::kRunning) {
            return precondition("job " + id +
                                " is RUNNING; cancel it and wait for it to end before deleting it");
          }
          SQLite::Statement events(impl_->db, "DELETE FROM job_events WHERE job_id = ?");
          events.bind(1, id);
          events.exec();
          SQLite::Statement jobs(impl_->db, "DELETE FROM jobs WHERE id = ?");
          jobs.bind(1, id);
          jobs.exec();
          txn.commit();
        }
        // Files after rows: a crash in between leaves an orphan directory (remove_orphan_dirs),
        // never a job whose files are gone.
        std::error_code ec;
        const auto dir = impl_->data_dir / "jobs" / id;
        std::filesystem::remove_all(dir, ec);
        if (ec) {
          return internal("remove", "job " + id + " is deleted but " + shown(dir.string()) +
                                        " could not be removed: " + ec.message());
        }
        return {};
      },
      /*record=*/true);
}

StoreResult<JobRecord> JobStore::transition(const std::string& id, JobState from, JobState to,
                                            const std::string& message) {
  return impl_->guarded(
      "transition",
      [&]() -> StoreResult<JobRecord> {
        std::vector<FieldError> errors;
        check_job_id(errors, id);
        if (!errors.empty()) return invalid(std::move(errors));
        if (!allowed(from, to)) {
          return precondition("job " + id + ": " + state_text(from) + " -> " + state_text(to) +
                              " is not a legal transition");
        }
        SQLite::Transaction txn(impl_->db, SQLite::TransactionBehavior::IMMEDIATE);
        auto job = impl_->find(id);
        if (!job) return not_found(id);
        if (job->state != from) {
          return precondition("job " + id + " is " + state_text(job->state) + ", not " +
                              state_text(from) + "; cannot go " + state_text(from) + " -> " +
                              state_text(to));
        }
        impl_->set_state(id, to, message);
        txn.commit();
        return *impl_->find(id);
      },
      /*record=*/true);
}

StoreResult<std::optional<JobRecord>> JobStore::next_queued() {
  return impl_->guarded("next_queued", [&]() -> StoreResult<std::optional<JobRecord>> {
    // IMMEDIATE takes the write lock before reading, so no other handle can claim the same
    // job between the SELECT and the UPDATE.
    SQLite::Transaction txn(impl_->db, SQLite::TransactionBehavior::IMMEDIATE);
    // A job waits while the job it starts from is still QUEUED or RUNNING; once that one has
    // ended, however, it is claimed (and fails at once if there is no final state).
    SQLite::Statement q(impl_->db, R"sql(
SELECT id FROM jobs AS j WHERE state = 'QUEUED' AND NOT EXISTS (
  SELECT 1 FROM jobs AS s WHERE s.id = j.start_job_id AND s.state IN ('QUEUED', 'RUNNING'))
ORDER BY ord LIMIT 1)sql");
    if (!q.executeStep()) return std::optional<JobRecord>();
    const std::string id = q.getColumn(0).getString();
    q.reset();
    impl_->set_state(id, JobState::kRunning, "claimed by a worker");
    // A new attempt: where the last one ran, and what its worker reported, is of the past.
    SQLite::Statement clear(impl_->db, R"sql(
UPDATE jobs SET executor_job_id = '', executor_node = '', worker_token_sha256 = '',
  reported_attempt = attempts, reported_seq = 0 WHERE id = ?)sql");
    clear.bind(1, id);
    clear.exec();
    txn.commit();
    return impl_->find(id);
  });
}

StoreResult<std::vector<JobRecord>> JobStore::requeue_running() {
  return impl_->guarded(
      "requeue_running",
      [&]() -> StoreResult<std::vector<JobRecord>> {
        SQLite::Transaction txn(impl_->db, SQLite::TransactionBehavior::IMMEDIATE);
        std::vector<std::pair<std::string, bool>> running;  // id, cancel requested
        {
          SQLite::Statement q(impl_->db,
                              "SELECT id, cancel_requested FROM jobs WHERE state = 'RUNNING' "
                              "ORDER BY ord");
          while (q.executeStep()) {
            running.emplace_back(q.getColumn(0).getString(), q.getColumn(1).getInt() != 0);
          }
        }
        for (const auto& [id, cancelled] : running) {
          if (cancelled) {
            impl_->set_state(id, JobState::kCancelled, "cancelled; the server restarted meanwhile");
          } else {
            impl_->set_state(id, JobState::kQueued, "requeued after a server restart");
          }
        }
        txn.commit();
        std::vector<JobRecord> requeued;
        for (const auto& [id, cancelled] : running) {
          if (!cancelled) requeued.push_back(*impl_->find(id));
        }
        return requeued;
      },
      /*record=*/true);
}

StoreStatus JobStore::update_progress(const std::string& id, const JobProgress& progress) {
  return impl_->guarded("update_progress", [&]() -> StoreStatus {
    std::vector<FieldError> errors;
    check_job_id(errors, id);
    if (progress.step < 0) {
      errors.push_back({"progress.step", "must be >= 0, got " + std::to_string(progress.step)});
    }
    if (progress.total_steps < 0) {
      errors.push_back(
          {"progress.total_steps", "must be >= 0, got " + std::to_string(progress.total_steps)});
    }
    if (!(progress.simulated_time_s >= 0.0)) {
      errors.push_back({"progress.simulated_time_s",
                        "must be >= 0, got " + std::to_string(progress.simulated_time_s)});
    }
    if (!(progress.end_time_s >= 0.0)) {
      errors.push_back(
          {"progress.end_time_s", "must be >= 0, got " + std::to_string(progress.end_time_s)});
    }
    if (!(progress.particle_steps_per_s >= 0.0)) {
      errors.push_back({"progress.particle_steps_per_s",
                        "must be >= 0, got " + std::to_string(progress.particle_steps_per_s)});
    }
    if (!errors.empty()) return invalid(std::move(errors));
    SQLite::Transaction txn(impl_->db, SQLite::TransactionBehavior::IMMEDIATE);
    if (auto job = impl_->find_running(id, "reports progress"); !job) return job.error();
    SQLite::Statement q(impl_->db,
                        "UPDATE jobs SET step = ?, total_steps = ?, simulated_time_s = ?, "
                        "end_time_s = ?, particle_steps_per_s = ? WHERE id = ?");
    q.bind(1, progress.step);
    q.bind(2, progress.total_steps);
    q.bind(3, progress.simulated_time_s);
    q.bind(4, progress.end_time_s);
    q.bind(5, progress.particle_steps_per_s);
    q.bind(6, id);
    q.exec();
    txn.commit();
    return {};
  });
}

StoreResult<std::int64_t> JobStore::queue_position(const std::string& id) {
  return impl_->guarded("queue_position", [&]() -> StoreResult<std::int64_t> {
    SQLite::Statement q(impl_->db,
                        "SELECT COUNT(*) FROM jobs WHERE state = 'QUEUED' AND ord <= "
                        "(SELECT ord FROM jobs WHERE id = ? AND state = 'QUEUED')");
    q.bind(1, id);
    q.executeStep();
    return q.getColumn(0).getInt64();
  });
}

StoreResult<std::map<JobState, std::int64_t>> JobStore::count_by_state() {
  return impl_->guarded("count_by_state", [&]() -> StoreResult<std::map<JobState, std::int64_t>> {
    std::map<JobState, std::int64_t> counts;
    for (const JobState s : kAllJobStates) counts[s] = 0;
    SQLite::Statement q(impl_->db, "SELECT state, COUNT(*) FROM jobs GROUP BY state");
    while (q.executeStep()) {
      if (const auto s = parse_job_state(q.getColumn(0).getString())) {
        counts[*s] = q.getColumn(1).getInt64();
      }
    }
    return counts;
  });
}

StoreResult<std::vector<JobRecord>> JobStore::running_jobs() {
  return impl_->guarded("running_jobs", [&]() -> StoreResult<std::vector<JobRecord>> {
    SQLite::Statement q(impl_->db, "SELECT " + job_columns(true) +
                                       " FROM jobs WHERE state = 'RUNNING' ORDER BY ord");
    std::vector<JobRecord> jobs;
    while (q.executeStep()) jobs.push_back(impl_->read_job(q));
    return jobs;
  });
}

StoreResult<JobRecord> JobStore::requeue(const std::string& id, const std::string& message) {
  return impl_->guarded(
      "requeue",
      [&]() -> StoreResult<JobRecord> {
        std::vector<FieldError> errors;
        check_job_id(errors, id);
        if (!errors.empty()) return invalid(std::move(errors));
        SQLite::Transaction txn(impl_->db, SQLite::TransactionBehavior::IMMEDIATE);
        if (auto job = impl_->find_running(id, "goes back to the queue"); !job) return job;
        impl_->set_state(id, JobState::kQueued, message);
        txn.commit();
        return *impl_->find(id);
      },
      /*record=*/true);
}

}  // namespace hotbed::server
