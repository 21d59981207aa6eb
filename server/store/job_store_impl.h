#pragma once
// JobStore's state and the steps its calls share (internal to the store), so that each of the
// store's files (jobs, events, job directories, worker reports) works on the same handle.

#include <SQLiteCpp/SQLiteCpp.h>
#include <spdlog/spdlog.h>
#include <sqlite3.h>

#include <cstdint>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <string_view>

#include "server/store/disk_reserve.h"
#include "server/store/job_store.h"
#include "server/store/store_support.h"

namespace hotbed::server {

struct JobStore::Impl {
  explicit Impl(std::filesystem::path dir);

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
        if (e.getErrorCode() != SQLITE_FULL) return store_detail::internal(what, e.what());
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
        return store_detail::internal(what, e.what());
      }
    }
  }

  std::string new_job_id();

  Labels parse_labels(const std::string& json);

  // Reads a row selected with job_columns().
  JobRecord read_job(SQLite::Statement& q);

  // The job `id`, if it exists and (when `owner` is given) belongs to `owner`.
  std::optional<JobRecord> find(const std::string& id, const std::string* owner = nullptr);

  // RUNNING job `id`, or NOT_FOUND, or FAILED_PRECONDITION "job … is S; only a RUNNING job
  // <does>" for a job in any other state.
  StoreResult<JobRecord> find_running(const std::string& id, std::string_view does);

  // Sets the state with the bookkeeping each target state needs; the caller checked legality.
  void set_state(const std::string& id, JobState to, const std::string& message);

  std::filesystem::path data_dir;
  std::mutex mutex;
  SQLite::Database db;
  DiskReserve reserve;
  std::mt19937_64 rng;
};

}  // namespace hotbed::server
