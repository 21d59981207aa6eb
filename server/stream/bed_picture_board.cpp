#include "server/stream/bed_picture_board.h"

#include <algorithm>

#include "server/stream/bed_picture_json.h"

namespace hotbed::server {

void BedPictureBoard::put(const std::string& job_id, const sim::BedPicture& picture) {
  auto json = std::make_shared<const std::string>(bed_picture_json(picture));
  std::lock_guard lock(mutex_);
  // The job moves to the back: the jobs that sent a picture least recently give way first.
  if (pictures_.count(job_id)) order_.erase(std::find(order_.begin(), order_.end(), job_id));
  order_.push_back(job_id);
  pictures_[job_id] = std::move(json);
  if (order_.size() > kJobs) {
    pictures_.erase(order_.front());
    order_.pop_front();
  }
}

std::shared_ptr<const std::string> BedPictureBoard::get(const std::string& job_id) const {
  std::lock_guard lock(mutex_);
  auto it = pictures_.find(job_id);
  return it == pictures_.end() ? nullptr : it->second;
}

}  // namespace hotbed::server
