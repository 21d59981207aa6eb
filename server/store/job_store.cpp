#include "server/store/job_store.h"

#include <SQLiteCpp/SQLiteCpp.h>
#include <spdlog/spdlog.h>
#include <sqlite3.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <mutex>
#include <random>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "hotbed/core/json_quote.h"
#include "hotbed/core/sha256.h"

namespace hotbed::server {
namespace {

// One entry per schema version; entry i takes the database from version i to i + 1. Released
// entries are never edited: a change of layout is a new entry at the end.
constexpr std::array<const char*, 4> kMigrations = {
    R"sql(
CREATE TABLE jobs (
  ord INTEGER PRIMARY KEY AUTOINCREMENT,  -- creation order: list() pages, the queue's order
  id TEXT NOT NULL UNIQUE,
  request_id TEXT NOT NULL DEFAULT '',
  owner TEXT NOT NULL,
  name TEXT NOT NULL DEFAULT '',
  labels TEXT NOT NULL DEFAULT '{}',      -- JSON object of strings
  state TEXT NOT NULL
    CHECK (state IN ('QUEUED', 'RUNNING', 'SUCCEEDED', 'FAILED', 'CANCELLED')),
  case_json TEXT NOT NULL,
  case_hash TEXT NOT NULL,
  created_ms INTEGER NOT NULL,
  started_ms INTEGER,
  ended_ms INTEGER,
  message TEXT NOT NULL DEFAULT '',
  error TEXT NOT NULL DEFAULT '',
  step INTEGER NOT NULL DEFAULT 0,
  total_steps INTEGER NOT NULL DEFAULT 0,
  simulated_time_s REAL NOT NULL DEFAULT 0,
  end_time_s REAL NOT NULL DEFAULT 0,
  attempts INTEGER NOT NULL DEFAULT 0,
  cancel_requested INTEGER NOT NULL DEFAULT 0
);
CREATE UNIQUE INDEX jobs_owner_request ON jobs (owner, request_id) WHERE request_id <> '';
CREATE INDEX jobs_owner_ord ON jobs (owner, ord);
CREATE INDEX jobs_state_ord ON jobs (state, ord);
CREATE TABLE job_events (
  job_id TEXT NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,
  seq INTEGER NOT NULL,
  kind TEXT NOT NULL,
  payload BLOB NOT NULL,
  time_ms INTEGER NOT NULL,
  PRIMARY KEY (job_id, seq)  -- unique per job; replay from any seq is an index range
) WITHOUT ROWID;
)sql",
    // 2: the job whose final state this one starts from (CaseSpec.start_state.job_id).
    R"sql(
ALTER TABLE jobs ADD COLUMN start_job_id TEXT NOT NULL DEFAULT '';
)sql",
    // 3: the engine's throughput of a RUNNING job at its last progress report.
    R"sql(
ALTER TABLE jobs ADD COLUMN particle_steps_per_s REAL NOT NULL DEFAULT 0;
)sql",
    // 4: where an executor other than the in-process workers placed a RUNNING job (its Slurm
    // job id and node), the hash of the token its worker reports with, and the worker's
    // numbering of the events of that attempt stored so far (reported again: not stored twice).
    R"sql(
ALTER TABLE jobs ADD COLUMN executor_job_id TEXT NOT NULL DEFAULT '';
ALTER TABLE jobs ADD COLUMN executor_node TEXT NOT NULL DEFAULT '';
ALTER TABLE jobs ADD COLUMN worker_token_sha256 TEXT NOT NULL DEFAULT '';
ALTER TABLE jobs ADD COLUMN reported_attempt INTEGER NOT NULL DEFAULT 0;
ALTER TABLE jobs ADD COLUMN reported_seq INTEGER NOT NULL DEFAULT 0;
)sql"};

constexpr std::size_t kMaxShortField = 256;  // request_id, name, label keys and values [bytes]

std::int64_t now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// A value as it appears in messages: quoted, long ones cut.
std::string shown(std::string_view s) {
  constexpr std::size_t kShown = 64;
  std::string out = "\"";
  out += s.substr(0, kShown);
  if (s.size() > kShown) out += "...";
  return out + "\"";
}

StoreError invalid(std::vector<FieldError> fields) {
  std::string message = "invalid argument";
  if (fields.size() == 1) message += ": " + fields[0].field + " " + fields[0].message;
  return StoreError{ErrorCode::kInvalidArgument, std::move(message), std::move(fields)};
}

StoreError not_found(const std::string& id) {
  return StoreError{ErrorCode::kNotFound, "job " + shown(id) + " not found"};
}

StoreError precondition(std::string message) {
  return StoreError{ErrorCode::kFailedPrecondition, std::move(message)};
}

StoreError internal(const std::string& what, const std::string& detail) {
  return StoreError{ErrorCode::kInternal, "job store: " + what + ": " + detail};
}

std::string state_text(JobState s) { return std::string(job_state_name(s)); }

// Appends a problem when `value` is longer than kMaxShortField.
void check_length(std::vector<FieldError>& errors, const std::string& field,
                  const std::string& value) {
  if (value.size() > kMaxShortField) {
    errors.push_back({field, "must be at most " + std::to_string(kMaxShortField) + " bytes, got " +
                                 std::to_string(value.size()) + " bytes " + shown(value)});
  }
}

void check_owner(std::vector<FieldError>& errors, const std::string& owner) {
  if (owner.empty()) errors.push_back({"owner", "must not be empty, got \"\""});
  check_length(errors, "owner", owner);
}

void check_job_id(std::vector<FieldError>& errors, const std::string& id) {
  if (!is_job_id(id)) {
    errors.push_back({"job_id", "must be \"j-\" and 16 lowercase hex digits, got " + shown(id)});
  }
}

// INVALID_ARGUMENT naming each bad field of an owner's call on job `id`; nullopt when fine.
std::optional<StoreError> check_owned_call(const std::string& owner, const std::string& id) {
  std::vector<FieldError> errors;
  check_owner(errors, owner);
  check_job_id(errors, id);
  if (errors.empty()) return std::nullopt;
  return invalid(std::move(errors));
}

void check_labels(std::vector<FieldError>& errors, const std::string& field, const Labels& labels) {
  for (const auto& [key, value] : labels) {
    const std::string at = field + "[" + shown(key) + "]";
    if (key.empty()) errors.push_back({field, "keys must not be empty, got \"\""});
    check_length(errors, at + " key", key);
    check_length(errors, at, value);
  }
}

// JSON string literal of arbitrary bytes (control characters escaped, the rest kept as is).
void append_json_string(std::string& out, const std::string& s) { out += json_quote(s); }

std::string labels_to_json(const Labels& labels) {
  std::string out = "{";
  for (const auto& [key, value] : labels) {
    if (out.size() > 1) out += ',';
    append_json_string(out, key);
    out += ':';
    append_json_string(out, value);
  }
  return out + "}";
}

// Page tokens: "p" and the creation ordinal of the page's last job, in hex.
std::string encode_page_token(std::int64_t ord) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "p%llx", static_cast<unsigned long long>(ord));
  return buf;
}

std::optional<std::int64_t> decode_page_token(const std::string& token) {
  if (token.size() < 2 || token.size() > 17 || token[0] != 'p') return std::nullopt;
  std::uint64_t ord = 0;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data() + 1, end, ord, 16);
  if (ec != std::errc() || ptr != end || ord > INT64_MAX) return std::nullopt;
  return static_cast<std::int64_t>(ord);
}

// Job columns in the order read_job() reads them; list() leaves the case out and reads the
// ord after them, at index kJobColumnCount.
constexpr int kJobColumnCount = 22;

std::string job_columns(bool with_case) {
  return std::string("id, request_id, owner, name, labels, state, ") +
         (with_case ? "case_json" : "''") +
         ", case_hash, created_ms, started_ms, ended_ms, message, error, step, total_steps, "
         "simulated_time_s, end_time_s, attempts, cancel_requested, executor_job_id, "
         "executor_node, "
         "particle_steps_per_s";
}

std::optional<std::int64_t> optional_int(const SQLite::Column& c) {
  if (c.isNull()) return std::nullopt;
  return c.getInt64();
}

}  // namespace

struct JobStore::Impl {
  explicit Impl(std::filesystem::path dir)
      : data_dir(std::move(dir)),
        db(data_dir / "hotbed.db", SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE, kBusyTimeoutMs),
        reserve(data_dir) {
    std::random_device device;
    rng.seed((std::uint64_t{device()} << 32) ^ device());
  }

  // Runs `body` under the lock, turning any exception (SQLite, file system, memory) into an
  // INTERNAL error so none escapes the API. A full disk releases the reserve and runs `body`
  // once more (disk_reserve.h); full even then, it is RESOURCE_EXHAUSTED naming the disk.
  // `record` marks the writes that say what became of a job (its transitions, a cancel, a
  // delete): only they may spend the reserve.
  template <typename F>
  auto guarded(const char* what, F&& body, bool record = false) -> decltype(body()) {
    std::lock_guard lock(mutex);
    for (int attempt = 0;; ++attempt) {
      try {
        return body();
      } catch (const SQLite::Exception& e) {
        if (e.getErrorCode() != SQLITE_FULL) return internal(what, e.what());
        if (record && attempt == 0 && reserve.release()) {
          spdlog::error("event=disk_full data={} during={} action=reserve_released",
                        data_dir.string(), what);
          continue;
        }
        spdlog::error("event=disk_full data={} during={}", data_dir.string(), what);
        return StoreError{ErrorCode::kResourceExhausted,
                          std::string(what) + ": the disk of the data directory " +
                              data_dir.string() + " is full (" + e.what() + ")"};
      } catch (const std::exception& e) {
        return internal(what, e.what());
      }
    }
  }

  std::string new_job_id() {
    char buf[24];
    for (;;) {
      std::snprintf(buf, sizeof buf, "j-%016llx", static_cast<unsigned long long>(rng()));
      SQLite::Statement q(db, "SELECT 1 FROM jobs WHERE id = ?");
      q.bind(1, buf);
      if (!q.executeStep()) return buf;
    }
  }

  Labels parse_labels(const std::string& json) {
    Labels labels;
    SQLite::Statement q(db, "SELECT key, value FROM json_each(?)");
    q.bind(1, json);
    while (q.executeStep()) labels[q.getColumn(0).getString()] = q.getColumn(1).getString();
    return labels;
  }

  // Reads a row selected with job_columns().
  JobRecord read_job(SQLite::Statement& q) {
    JobRecord r;
    r.id = q.getColumn(0).getString();
    r.request_id = q.getColumn(1).getString();
    r.owner = q.getColumn(2).getString();
    r.name = q.getColumn(3).getString();
    r.labels = parse_labels(q.getColumn(4).getString());
    // The CHECK constraint admits only the five names.
    r.state = parse_job_state(q.getColumn(5).getString()).value_or(JobState::kFailed);
    r.case_json = q.getColumn(6).getString();
    r.case_hash = q.getColumn(7).getString();
    r.created_ms = q.getColumn(8).getInt64();
    r.started_ms = optional_int(q.getColumn(9));
    r.ended_ms = optional_int(q.getColumn(10));
    r.message = q.getColumn(11).getString();
    r.error = q.getColumn(12).getString();
    r.progress.step = q.getColumn(13).getInt64();
    r.progress.total_steps = q.getColumn(14).getInt64();
    r.progress.simulated_time_s = q.getColumn(15).getDouble();
    r.progress.end_time_s = q.getColumn(16).getDouble();
    r.attempts = q.getColumn(17).getInt();
    r.cancel_requested = q.getColumn(18).getInt() != 0;
    r.placement.executor_job_id = q.getColumn(19).getString();
    r.placement.node = q.getColumn(20).getString();
    r.progress.particle_steps_per_s = q.getColumn(kJobColumnCount - 1).getDouble();
    return r;
  }

  // The job `id`, if it exists and (when `owner` is given) belongs to `owner`.
  std::optional<JobRecord> find(const std::string& id, const std::string* owner = nullptr) {
    SQLite::Statement q(db, "SELECT " + job_columns(true) + " FROM jobs WHERE id = ?");
    q.bind(1, id);
    if (!q.executeStep()) return std::nullopt;
    JobRecord r = read_job(q);
    if (owner && r.owner != *owner) return std::nullopt;
    return r;
  }

  // RUNNING job `id`, or NOT_FOUND, or FAILED_PRECONDITION "job … is S; only a RUNNING job
  // <does>" for a job in any other state.
  StoreResult<JobRecord> find_running(const std::string& id, std::string_view does) {
    auto job = find(id);
    if (!job) return not_found(id);
    if (job->state != JobState::kRunning)
      return precondition("job " + id + " is " + state_text(job->state) + "; only a RUNNING job " +
                          std::string(does));
    return *job;
  }

  // Sets the state with the bookkeeping each target state needs; the caller checked legality.
  void set_state(const std::string& id, JobState to, const std::string& message) {
    SQLite::Statement q(db, R"sql(
UPDATE jobs SET
  state = ?1,
  message = ?2,
  started_ms = CASE WHEN ?1 = 'RUNNING' THEN COALESCE(started_ms, ?3) ELSE started_ms END,
  attempts = attempts + (CASE WHEN ?1 = 'RUNNING' THEN 1 ELSE 0 END),
  ended_ms = CASE WHEN ?1 IN ('SUCCEEDED', 'FAILED', 'CANCELLED') THEN ?3 ELSE NULL END,
  error = CASE WHEN ?1 = 'FAILED' THEN ?2 ELSE '' END
WHERE id = ?4)sql");
    q.bind(1, state_text(to));
    q.bind(2, message);
    q.bind(3, now_ms());
    q.bind(4, id);
    q.exec();
  }

  void migrate() {
    SQLite::Transaction txn(db, SQLite::TransactionBehavior::IMMEDIATE);
    db.exec(
        "CREATE TABLE IF NOT EXISTS schema_version ("
        "version INTEGER PRIMARY KEY, applied_ms INTEGER NOT NULL)");
    const int current =
        db.execAndGet("SELECT COALESCE(MAX(version), 0) FROM schema_version").getInt();
    const int latest = static_cast<int>(kMigrations.size());
    if (current > latest) {
      throw std::runtime_error("database schema version " + std::to_string(current) +
                               " is newer than this server's " + std::to_string(latest));
    }
    for (int v = current; v < latest; ++v) {
      db.exec(kMigrations[v]);
      SQLite::Statement q(db, "INSERT INTO schema_version (version, applied_ms) VALUES (?, ?)");
      q.bind(1, v + 1);
      q.bind(2, now_ms());
      q.exec();
    }
    txn.commit();
  }

  std::filesystem::path data_dir;
  std::mutex mutex;
  SQLite::Database db;
  DiskReserve reserve;
  std::mt19937_64 rng;
};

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
    impl->migrate();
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

StoreResult<std::int64_t> JobStore::append_event(const std::string& id, const std::string& kind,
                                                 std::string_view payload) {
  return impl_->guarded("append_event", [&]() -> StoreResult<std::int64_t> {
    std::vector<FieldError> errors;
    check_job_id(errors, id);
    if (kind.empty()) errors.push_back({"kind", "must not be empty, got \"\""});
    check_length(errors, "kind", kind);
    if (!errors.empty()) return invalid(std::move(errors));
    SQLite::Transaction txn(impl_->db, SQLite::TransactionBehavior::IMMEDIATE);
    {
      SQLite::Statement q(impl_->db, "SELECT 1 FROM jobs WHERE id = ?");
      q.bind(1, id);
      if (!q.executeStep()) return not_found(id);
    }
    std::int64_t seq = 0;
    {
      SQLite::Statement q(impl_->db,
                          "SELECT COALESCE(MAX(seq), 0) + 1 FROM job_events WHERE job_id = ?");
      q.bind(1, id);
      q.executeStep();
      seq = q.getColumn(0).getInt64();
    }
    SQLite::Statement insert(
        impl_->db,
        "INSERT INTO job_events (job_id, seq, kind, payload, time_ms) VALUES (?, ?, ?, ?, ?)");
    insert.bind(1, id);
    insert.bind(2, seq);
    insert.bind(3, kind);
    // A null pointer would bind NULL; an empty payload is a zero-length blob.
    insert.bind(4, payload.empty() ? "" : payload.data(), static_cast<int>(payload.size()));
    insert.bind(5, now_ms());
    insert.exec();
    txn.commit();
    return seq;
  });
}

StoreResult<std::vector<JobEvent>> JobStore::events(const std::string& id, std::int64_t from_seq,
                                                    int limit) {
  return impl_->guarded("events", [&]() -> StoreResult<std::vector<JobEvent>> {
    std::vector<FieldError> errors;
    check_job_id(errors, id);
    if (from_seq < 0) {
      errors.push_back({"from_seq", "must be >= 0, got " + std::to_string(from_seq)});
    }
    if (limit <= 0) errors.push_back({"limit", "must be > 0, got " + std::to_string(limit)});
    if (!errors.empty()) return invalid(std::move(errors));
    // One read transaction: the job check and the events see the same snapshot.
    SQLite::Transaction txn(impl_->db);
    {
      SQLite::Statement q(impl_->db, "SELECT 1 FROM jobs WHERE id = ?");
      q.bind(1, id);
      if (!q.executeStep()) return not_found(id);
    }
    SQLite::Statement q(impl_->db,
                        "SELECT seq, kind, payload, time_ms FROM job_events "
                        "WHERE job_id = ? AND seq >= ? ORDER BY seq LIMIT ?");
    q.bind(1, id);
    q.bind(2, from_seq);
    q.bind(3, limit);
    std::vector<JobEvent> out;
    while (q.executeStep()) {
      JobEvent e;
      e.job_id = id;
      e.seq = q.getColumn(0).getInt64();
      e.kind = q.getColumn(1).getString();
      const SQLite::Column payload = q.getColumn(2);
      const auto* bytes = static_cast<const char*>(payload.getBlob());
      if (bytes) e.payload.assign(bytes, static_cast<std::size_t>(payload.getBytes()));
      e.time_ms = q.getColumn(3).getInt64();
      out.push_back(std::move(e));
    }
    return out;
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

StoreResult<std::filesystem::path> JobStore::job_dir(const std::string& id) {
  std::vector<FieldError> errors;
  check_job_id(errors, id);
  if (!errors.empty()) return invalid(std::move(errors));
  // The id's form keeps the path inside DIR/jobs (no separators, no "..").
  const auto dir = impl_->data_dir / "jobs" / id;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return internal("job_dir", "cannot create " + shown(dir.string()) + ": " + ec.message());
  return dir;
}

StoreResult<int> JobStore::remove_orphan_dirs() {
  return impl_->guarded("remove_orphan_dirs", [&]() -> StoreResult<int> {
    int removed = 0;
    std::vector<std::filesystem::path> dirs;
    for (const auto& entry : std::filesystem::directory_iterator(impl_->data_dir / "jobs")) {
      // Only names a job could have: anything else in DIR/jobs is not ours to delete.
      if (entry.is_directory() && is_job_id(entry.path().filename().string())) {
        dirs.push_back(entry.path());
      }
    }
    SQLite::Statement q(impl_->db, "SELECT 1 FROM jobs WHERE id = ?");
    for (const auto& dir : dirs) {
      q.reset();
      q.bind(1, dir.filename().string());
      if (q.executeStep()) continue;
      std::filesystem::remove_all(dir);
      ++removed;
    }
    return removed;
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

StoreStatus JobStore::place(const std::string& id, const std::string& executor_job_id,
                            const std::string& worker_token_sha256) {
  return impl_->guarded(
      "place",
      [&]() -> StoreStatus {
        std::vector<FieldError> errors;
        check_job_id(errors, id);
        if (executor_job_id.empty())
          errors.push_back({"executor_job_id", "must not be empty, got \"\""});
        check_length(errors, "executor_job_id", executor_job_id);
        if (!errors.empty()) return invalid(std::move(errors));
        SQLite::Transaction txn(impl_->db, SQLite::TransactionBehavior::IMMEDIATE);
        if (auto job = impl_->find_running(id, "is placed"); !job) return job.error();
        SQLite::Statement q(impl_->db,
                            "UPDATE jobs SET executor_job_id = ?, worker_token_sha256 = ? "
                            "WHERE id = ?");
        q.bind(1, executor_job_id);
        q.bind(2, worker_token_sha256);
        q.bind(3, id);
        q.exec();
        txn.commit();
        return {};
      },
      /*record=*/true);
}

StoreStatus JobStore::set_node(const std::string& id, const std::string& node) {
  return impl_->guarded("set_node", [&]() -> StoreStatus {
    std::vector<FieldError> errors;
    check_job_id(errors, id);
    check_length(errors, "node", node);
    if (!errors.empty()) return invalid(std::move(errors));
    SQLite::Statement q(impl_->db, "UPDATE jobs SET executor_node = ? WHERE id = ?");
    q.bind(1, node);
    q.bind(2, id);
    if (q.exec() == 0) return not_found(id);
    return {};
  });
}

StoreResult<WorkerCredentials> JobStore::worker_credentials(const std::string& id) {
  return impl_->guarded("worker_credentials", [&]() -> StoreResult<WorkerCredentials> {
    SQLite::Statement q(impl_->db,
                        "SELECT worker_token_sha256, attempts, reported_seq, state FROM jobs "
                        "WHERE id = ?");
    q.bind(1, id);
    if (!q.executeStep()) return not_found(id);
    WorkerCredentials c;
    c.token_sha256 = q.getColumn(0).getString();
    c.attempt = q.getColumn(1).getInt();
    c.reported_seq = q.getColumn(2).getInt64();
    c.state = parse_job_state(q.getColumn(3).getString()).value_or(JobState::kFailed);
    return c;
  });
}

StoreResult<ReportedAppend> JobStore::append_reported(const std::string& id, int attempt,
                                                      std::int64_t first_seq,
                                                      const std::vector<ReportedEvent>& events) {
  return impl_->guarded("append_reported", [&]() -> StoreResult<ReportedAppend> {
    std::vector<FieldError> errors;
    check_job_id(errors, id);
    if (first_seq < 1)
      errors.push_back({"first_seq", "must be >= 1, got " + std::to_string(first_seq)});
    for (std::size_t i = 0; i < events.size(); ++i) {
      const std::string field = "events[" + std::to_string(i) + "].kind";
      if (events[i].kind.empty()) errors.push_back({field, "must not be empty, got \"\""});
      check_length(errors, field, events[i].kind);
    }
    if (!errors.empty()) return invalid(std::move(errors));
    SQLite::Transaction txn(impl_->db, SQLite::TransactionBehavior::IMMEDIATE);
    std::int64_t reported = 0;
    {
      SQLite::Statement q(impl_->db, "SELECT attempts, reported_seq, state FROM jobs WHERE id = ?");
      q.bind(1, id);
      if (!q.executeStep()) return not_found(id);
      if (q.getColumn(0).getInt() != attempt) {
        return precondition("job " + id + " is at attempt " +
                            std::to_string(q.getColumn(0).getInt()) + ", not " +
                            std::to_string(attempt) + "; a worker of an earlier attempt reports");
      }
      if (q.getColumn(2).getString() != "RUNNING") {
        return precondition("job " + id + " is " + q.getColumn(2).getString() +
                            "; only a RUNNING job's worker reports events");
      }
      reported = q.getColumn(1).getInt64();
    }
    // The worker sends again what it has no acknowledgement for: what is already stored is
    // skipped, and a batch that starts past the next one expected would leave a gap.
    if (first_seq > reported + 1) {
      return precondition("job " + id + ": the worker's events start at " +
                          std::to_string(first_seq) + " but " + std::to_string(reported) +
                          " are stored; send from " + std::to_string(reported + 1));
    }
    std::int64_t seq = 0;
    {
      SQLite::Statement q(impl_->db,
                          "SELECT COALESCE(MAX(seq), 0) FROM job_events WHERE job_id = ?");
      q.bind(1, id);
      q.executeStep();
      seq = q.getColumn(0).getInt64();
    }
    ReportedAppend appended;
    const std::int64_t ms = now_ms();
    SQLite::Statement insert(
        impl_->db,
        "INSERT INTO job_events (job_id, seq, kind, payload, time_ms) VALUES (?, ?, ?, ?, ?)");
    for (std::size_t i = 0; i < events.size(); ++i) {
      if (first_seq + static_cast<std::int64_t>(i) <= reported) continue;
      const ReportedEvent& e = events[i];
      insert.bind(1, id);
      insert.bind(2, ++seq);
      insert.bind(3, e.kind);
      insert.bind(4, e.payload.empty() ? "" : e.payload.data(), static_cast<int>(e.payload.size()));
      insert.bind(5, ms);
      insert.exec();
      insert.reset();
      appended.stored.push_back(JobEvent{id, seq, e.kind, e.payload, ms});
    }
    appended.acknowledged_seq =
        std::max(reported, first_seq + static_cast<std::int64_t>(events.size()) - 1);
    SQLite::Statement update(impl_->db, "UPDATE jobs SET reported_seq = ? WHERE id = ?");
    update.bind(1, appended.acknowledged_seq);
    update.bind(2, id);
    update.exec();
    txn.commit();
    return appended;
  });
}

}  // namespace hotbed::server
