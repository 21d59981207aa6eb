// The job store's migrations, and bringing a database up to the latest of them.

#include "server/store/store_schema.h"

#include <SQLiteCpp/SQLiteCpp.h>

#include <array>
#include <stdexcept>
#include <string>

#include "server/store/store_support.h"

namespace hotbed::server::store_detail {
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

}  // namespace

void migrate_to_latest(SQLite::Database& db) {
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

}  // namespace hotbed::server::store_detail
