#pragma once
// The newest picture of each running job's bed (sim/bed_picture.h), kept in memory for the
// dashboard's job page: each snapshot the engine writes replaces the job's picture. Pictures
// are never stored (results.h5 holds the snapshots); a job run on a cluster node sends none.
// The pictures of the kJobs jobs that sent one last are kept, finished ones included, so a page
// opened just after the end still shows the bed.
//
// JSON, lengths in mm and temperatures in K, one entry per sphere:
//   {"time_s": t, "width_mm": W, "height_mm": H,
//    "x": […], "z": […], "r": […], "t": […], "size": […]}   size: spheres in its body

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
  std::deque<std::string> order_;  ///< jobs by their first picture, the oldest first
};

/// The picture as the JSON above.
std::string bed_picture_json(const sim::BedPicture& picture);

}  // namespace hotbed::server
