#include "server/events/job_state_proto.h"

#include <google/protobuf/util/time_util.h>

#include <chrono>

namespace hotbed::server {

v1::JobState to_proto(std::optional<JobState> state) {
  if (!state) return v1::JOB_STATE_UNSPECIFIED;
  switch (*state) {
    case JobState::kQueued:
      return v1::JOB_STATE_QUEUED;
    case JobState::kRunning:
      return v1::JOB_STATE_RUNNING;
    case JobState::kSucceeded:
      return v1::JOB_STATE_SUCCEEDED;
    case JobState::kFailed:
      return v1::JOB_STATE_FAILED;
    case JobState::kCancelled:
      return v1::JOB_STATE_CANCELLED;
  }
  return v1::JOB_STATE_UNSPECIFIED;
}

std::optional<JobState> from_proto(v1::JobState state) {
  switch (state) {
    case v1::JOB_STATE_QUEUED:
      return JobState::kQueued;
    case v1::JOB_STATE_RUNNING:
      return JobState::kRunning;
    case v1::JOB_STATE_SUCCEEDED:
      return JobState::kSucceeded;
    case v1::JOB_STATE_FAILED:
      return JobState::kFailed;
    case v1::JOB_STATE_CANCELLED:
      return JobState::kCancelled;
    default:
      return std::nullopt;
  }
}

v1::JobEvent make_state_change(v1::JobState from, v1::JobState to, const std::string& message) {
  v1::JobEvent e;
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  *e.mutable_time() = google::protobuf::util::TimeUtil::MillisecondsToTimestamp(ms);
  auto* s = e.mutable_state_change();
  s->set_from_state(from);
  s->set_to_state(to);
  s->set_message(message);
  return e;
}

}  // namespace hotbed::server
