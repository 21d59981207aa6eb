// JobStore: each job's directory DIR/jobs/<id>/, and removing those left without a job.

#include <SQLiteCpp/SQLiteCpp.h>

#include <system_error>
#include <utility>

#include "server/store/job_store.h"
#include "server/store/job_store_impl.h"

namespace hotbed::server {

using store_detail::check_job_id;
using store_detail::internal;
using store_detail::invalid;
using store_detail::shown;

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

}  // namespace hotbed::server
