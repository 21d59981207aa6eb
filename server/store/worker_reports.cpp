// JobStore: what executors record of a RUNNING job (where it was placed, its node) and the
// events its remote worker reports, each stored once however often sent.

#include <SQLiteCpp/SQLiteCpp.h>

#include <algorithm>
#include <cstdint>
#include <utility>

#include "server/store/job_store.h"
#include "server/store/job_store_impl.h"

namespace hotbed::server {

using store_detail::check_job_id;
using store_detail::check_length;
using store_detail::invalid;
using store_detail::not_found;
using store_detail::now_ms;
using store_detail::precondition;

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
