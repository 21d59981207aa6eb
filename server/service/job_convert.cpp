#include "server/service/job_convert.h"

#include <google/protobuf/util/json_util.h>
#include <google/protobuf/util/time_util.h>

#include <chrono>

namespace hotbed::server {
namespace {

void set_time(google::protobuf::Timestamp* t, std::int64_t ms) {
  *t = google::protobuf::util::TimeUtil::MillisecondsToTimestamp(ms);
}

}  // namespace

std::int64_t now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

v1::Job to_proto(const JobRecord& r, bool full, int queue_position) {
  v1::Job job;
  job.set_id(r.id);
  job.set_name(r.name);
  for (const auto& [k, v] : r.labels) (*job.mutable_labels())[k] = v;
  job.set_state(to_proto(r.state));
  job.set_owner(r.owner);
  job.set_request_id(r.request_id);
  set_time(job.mutable_create_time(), r.created_ms);
  if (r.started_ms) set_time(job.mutable_start_time(), *r.started_ms);
  if (r.ended_ms) set_time(job.mutable_end_time(), *r.ended_ms);
  copy_progress(r.progress, *job.mutable_progress());
  job.set_queue_position(r.state == JobState::kQueued ? queue_position : 0);
  job.set_attempts(r.attempts);
  if (!r.placement.executor_job_id.empty()) {
    // Slurm is the one executor that places jobs outside the server.
    job.mutable_placement()->set_executor("slurm");
    job.mutable_placement()->set_executor_job_id(r.placement.executor_job_id);
    job.mutable_placement()->set_node(r.placement.node);
  }
  if (r.state == JobState::kFailed) {
    job.set_error_message(r.error.empty() ? r.message : r.error);
  } else if (r.state == JobState::kCancelled) {
    job.set_error_message(r.message);
  }
  if (full && !r.case_json.empty()) {
    google::protobuf::util::JsonParseOptions options;
    options.ignore_unknown_fields = true;
    (void)google::protobuf::util::JsonStringToMessage(r.case_json, job.mutable_case_spec(),
                                                      options);
  }
  return job;
}

std::optional<v1::JobEvent> to_proto(const JobEvent& stored) {
  v1::JobEvent e;
  if (!e.ParseFromString(stored.payload)) return std::nullopt;
  e.set_seq(static_cast<std::uint64_t>(stored.seq));
  if (!e.has_time()) set_time(e.mutable_time(), stored.time_ms);
  return e;
}

bool is_terminal_event(const v1::JobEvent& e) {
  if (!e.has_state_change()) return false;
  const auto to = from_proto(e.state_change().to_state());
  return to && is_terminal(*to);
}

}  // namespace hotbed::server
