#pragma once
// The newest picture of each running job's bed (sim/bed_picture.h), kept in memory for the
// dashboard's job page: each snapshot the engine writes replaces the job's picture. Pictures
// are never stored (results.h5 holds the snapshots); a job run on a cluster node sends none.
// The pictures of the kJobs jobs that sent one last are kept, finished ones included, so a page
// opened just after the end still shows the bed. Each is kept as its JSON (bed_picture_json.h),
// made once on the engine's thread.

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "hotbed/sim/bed_picture.h"

namespace hotbed::server {

class BedPictureBoard {
 public:
  static constexpr std::size_t kJobs = 64;

  /// Replaces `job_id`'s picture; from the engine's thread, so it only formats and swaps.
  void put(const std::string& job_id, const sim::BedPicture& picture);
  /// The job's newest picture as JSON, or nullptr when it has sent none.
  std::shared_ptr<const std::string> get(const std::string& job_id) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const std::string>> pictures_;
  std::deque<std::string> order_;  ///< jobs by their newest picture, the least recent first
};

}  // namespace hotbed::server
