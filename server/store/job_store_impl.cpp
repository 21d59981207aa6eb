// The steps JobStore's calls share: job ids, reading a job back, and its state changes.

#include "server/store/job_store_impl.h"

#include <cstdio>
#include <utility>

namespace hotbed::server {

using store_detail::job_columns;
using store_detail::kJobColumnCount;
using store_detail::not_found;
using store_detail::now_ms;
using store_detail::optional_int;
using store_detail::precondition;
using store_detail::state_text;

JobStore::Impl::Impl(std::filesystem::path dir)
    : data_dir(std::move(dir)),
      db(data_dir / "hotbed.db", SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE, kBusyTimeoutMs),
      reserve(data_dir) {
  std::random_device device;
  rng.seed((std::uint64_t{device()} << 32) ^ device());
}

std::string JobStore::Impl::new_job_id() {
  char buf[24];
  for (;;) {
    std::snprintf(buf, sizeof buf, "j-%016llx", static_cast<unsigned long long>(rng()));
    SQLite::Statement q(db, "SELECT 1 FROM jobs WHERE id = ?");
    q.bind(1, buf);
    if (!q.executeStep()) return buf;
  }
}

Labels JobStore::Impl::parse_labels(const std::string& json) {
  Labels labels;
  SQLite::Statement q(db, "SELECT key, value FROM json_each(?)");
  q.bind(1, json);
  while (q.executeStep()) labels[q.getColumn(0).getString()] = q.getColumn(1).getString();
  return labels;
}

JobRecord JobStore::Impl::read_job(SQLite::Statement& q) {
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

std::optional<JobRecord> JobStore::Impl::find(const std::string& id, const std::string* owner) {
  SQLite::Statement q(db, "SELECT " + job_columns(true) + " FROM jobs WHERE id = ?");
  q.bind(1, id);
  if (!q.executeStep()) return std::nullopt;
  JobRecord r = read_job(q);
  if (owner && r.owner != *owner) return std::nullopt;
  return r;
}

StoreResult<JobRecord> JobStore::Impl::find_running(const std::string& id, std::string_view does) {
  auto job = find(id);
  if (!job) return not_found(id);
  if (job->state != JobState::kRunning)
    return precondition("job " + id + " is " + state_text(job->state) + "; only a RUNNING job " +
                        std::string(does));
  return *job;
}

void JobStore::Impl::set_state(const std::string& id, JobState to, const std::string& message) {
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

}  // namespace hotbed::server
