// JobStore: the numbered events of a job, appended one at a time and read back from any seq.

#include <SQLiteCpp/SQLiteCpp.h>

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

}  // namespace hotbed::server
