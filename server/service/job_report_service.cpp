#include "server/service/job_report_service.h"

#include <spdlog/spdlog.h>

#include <string>
#include <utility>
#include <vector>

#include "hotbed/core/sha256.h"
#include "server/events/event_kinds.h"
#include "server/events/job_transition.h"
#include "server/events/progress_proto.h"

namespace hotbed::server {

namespace {

grpc::Status denied(const std::string& message) {
  return {grpc::StatusCode::PERMISSION_DENIED, message};
}

grpc::Status from_store(const StoreError& error) {
  switch (error.code) {
    case ErrorCode::kInvalidArgument:
      return {grpc::StatusCode::INVALID_ARGUMENT, error.message};
    case ErrorCode::kNotFound:
      return denied(error.message);
    case ErrorCode::kFailedPrecondition:
      return {grpc::StatusCode::FAILED_PRECONDITION, error.message};
    case ErrorCode::kResourceExhausted:
      return {grpc::StatusCode::RESOURCE_EXHAUSTED, error.message};
    default:
      return {grpc::StatusCode::INTERNAL, error.message};
  }
}

}  // namespace

JobReportService::JobReportService(JobStore& store, StreamHub& hub, ThroughputSink on_succeeded)
    : store_(store), hub_(hub), on_succeeded_(std::move(on_succeeded)) {}

grpc::Status JobReportService::Report(grpc::ServerContext*, const v1::ReportRequest* request,
                                      v1::ReportReply* reply) {
  const std::string& id = request->job_id();
  if (!is_job_id(id))
    return {grpc::StatusCode::INVALID_ARGUMENT,
            "job_id: must be \"j-\" and 16 lowercase hex digits"};
  auto credentials = store_.worker_credentials(id);
  // An unknown job and a wrong token read the same: nothing is learnt without the token.
  if (!credentials || credentials->token_sha256.empty() ||
      sha256_hex(request->token()) != credentials->token_sha256)
    return denied("token: not the worker token of job " + id);
  if (request->attempt() != credentials->attempt)
    return denied("attempt: job " + id + " is at attempt " + std::to_string(credentials->attempt) +
                  "; attempt " + std::to_string(request->attempt()) + " is over, stop");

  auto job = store_.find(id);
  if (!job) return from_store(job.error());
  // A job that has ended (a cancel won the race with the worker) takes nothing more.
  if (is_terminal(job->state)) {
    reply->set_acknowledged_seq(request->first_seq() + request->events_size() - 1);
    reply->set_outcome_recorded(request->outcome() != v1::WORKER_OUTCOME_UNSPECIFIED);
    reply->set_stop_requested(true);
    return grpc::Status::OK;
  }
  if (!request->node().empty() && request->node() != job->placement.node)
    (void)store_.set_node(id, request->node());

  reply->set_acknowledged_seq(credentials->reported_seq);
  if (request->events_size() > 0) {
    std::vector<ReportedEvent> events;
    events.reserve(request->events_size());
    for (const auto& e : request->events()) events.push_back({e.kind(), e.job_event()});
    auto appended = store_.append_reported(id, request->attempt(), request->first_seq(), events);
    if (!appended) return from_store(appended.error());
    for (const JobEvent& stored : appended->stored) hub_.publish(stored);
    reply->set_acknowledged_seq(appended->acknowledged_seq);
  }
  if (request->has_progress())
    (void)store_.update_progress(id, stored_progress(request->progress()));
  reply->set_stop_requested(job->cancel_requested);
  if (request->outcome() == v1::WORKER_OUTCOME_UNSPECIFIED) return grpc::Status::OK;
  return record_outcome(*request, *reply);
}

void JobReportService::record_log_line(const std::string& id, const std::string& text) {
  v1::JobEvent event;
  event.mutable_log_line()->set_level(v1::LOG_LEVEL_INFO);
  event.mutable_log_line()->set_text(text);
  auto seq = store_.append_event(id, std::string(kLogEventKind), event.SerializeAsString());
  if (seq) hub_.publish(id, *seq);
}

grpc::Status JobReportService::record_outcome(const v1::ReportRequest& request,
                                              v1::ReportReply& reply) {
  const std::string& id = request.job_id();
  // The outcome comes after the last event: with events still missing it waits.
  if (request.outcome_seq() != reply.acknowledged_seq() + 1) return grpc::Status::OK;
  auto job = store_.find(id);
  if (!job) return from_store(job.error());
  const std::string& message = request.outcome_message();
  StoreResult<JobRecord> done = *job;
  switch (request.outcome()) {
    case v1::WORKER_OUTCOME_SUCCEEDED:
      done = record_transition(store_, hub_, id, JobState::kRunning, JobState::kSucceeded, message);
      if (done && on_succeeded_ && request.wall_seconds() > 0.0 && request.particle_steps() > 0)
        on_succeeded_(static_cast<double>(request.particle_steps()) / request.wall_seconds());
      break;
    case v1::WORKER_OUTCOME_FAILED:
      spdlog::error("event=job_failed job={} error=\"{}\"", id, message);
      done = record_transition(store_, hub_, id, JobState::kRunning, JobState::kFailed, message);
      break;
    case v1::WORKER_OUTCOME_STOPPED:
      // Stopped by a signal after its checkpoint: a cancel ends here; anything else resumes in
      // a new attempt once the Slurm job is gone (the executor requeues it).
      if (job->cancel_requested)
        done = record_transition(store_, hub_, id, JobState::kRunning, JobState::kCancelled,
                                 job->message.empty() ? message : job->message);
      else
        record_log_line(id, "the worker stopped (" + message + "); it resumes in a new attempt");
      break;
    default:
      return {grpc::StatusCode::INVALID_ARGUMENT,
              "outcome: unknown value " + std::to_string(request.outcome())};
  }
  if (!done) return from_store(done.error());
  reply.set_outcome_recorded(true);
  return grpc::Status::OK;
}

}  // namespace hotbed::server
