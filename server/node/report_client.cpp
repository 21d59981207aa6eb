#include "server/node/report_client.h"

#include <algorithm>
#include <utility>

#include "server/events/progress_proto.h"

namespace hotbed::server {

namespace {
/// How long one Report call may take.
constexpr auto kCallDeadline = std::chrono::seconds(10);
constexpr auto kFirstBackoff = std::chrono::milliseconds(200);
}  // namespace

ReportClient::ReportClient(ReportTarget target, JobLogFile& log, std::function<void()> on_stop)
    : target_(std::move(target)),
      log_(log),
      on_stop_(std::move(on_stop)),
      stub_(v1::JobReports::NewStub(grpc::CreateChannel(target_.server, target_.credentials))),
      thread_([this] { run(); }) {}

ReportClient::~ReportClient() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  work_.notify_all();
  thread_.join();
}

void ReportClient::emit(std::string_view kind, const v1::JobEvent& event) {
  std::string payload;
  if (!event.SerializeToString(&payload)) {
    note(v1::LOG_LEVEL_ERROR, "an event of kind " + std::string(kind) + " could not be encoded");
    return;
  }
  {
    std::lock_guard lock(mutex_);
    unacked_.push_back({next_seq_++, std::string(kind), std::move(payload)});
  }
  work_.notify_all();
}

void ReportClient::progress(const JobProgress& p) {
  v1::JobProgress message;
  copy_progress(p, message);
  {
    std::lock_guard lock(mutex_);
    progress_ = std::move(message);
  }
  work_.notify_all();
}

bool ReportClient::finish(v1::WorkerOutcome outcome, const std::string& message,
                          double wall_seconds, std::int64_t particle_steps,
                          std::chrono::steady_clock::duration timeout) {
  std::unique_lock lock(mutex_);
  v1::ReportRequest fields;
  fields.set_outcome(outcome);
  fields.set_outcome_message(message);
  fields.set_outcome_seq(next_seq_);
  fields.set_wall_seconds(wall_seconds);
  fields.set_particle_steps(particle_steps);
  outcome_ = std::move(fields);
  work_.notify_all();
  done_.wait_for(lock, timeout, [&] { return outcome_recorded_ || superseded_; });
  return outcome_recorded_;
}

bool ReportClient::superseded() const {
  std::lock_guard lock(mutex_);
  return superseded_;
}

void ReportClient::run() {
  std::unique_lock lock(mutex_);
  auto backoff = std::chrono::milliseconds(kFirstBackoff);
  for (;;) {
    work_.wait(lock, [&] {
      return quit_ || superseded_ || !unacked_.empty() || progress_ ||
             (outcome_ && !outcome_recorded_);
    });
    if (quit_ || superseded_) return;
    if (send_once(lock)) {
      backoff = kFirstBackoff;
      continue;
    }
    if (superseded_) continue;
    // Unreachable: wait, then send everything unacknowledged again.
    work_.wait_for(lock, backoff, [&] { return quit_; });
    backoff = std::min<std::chrono::milliseconds>(backoff * 2, kMaxBackoff);
  }
}

bool ReportClient::send_once(std::unique_lock<std::mutex>& lock) {
  v1::ReportRequest request;
  request.set_job_id(target_.job_id);
  request.set_attempt(target_.attempt);
  request.set_token(target_.token);
  request.set_node(target_.node);
  const int n = std::min<int>(kBatch, static_cast<int>(unacked_.size()));
  if (n > 0) request.set_first_seq(unacked_.front().seq);
  for (int i = 0; i < n; ++i) {
    auto* e = request.add_events();
    e->set_kind(unacked_[i].kind);
    e->set_job_event(unacked_[i].payload);
  }
  std::optional<v1::JobProgress> sent_progress = progress_;
  if (sent_progress) *request.mutable_progress() = *sent_progress;
  // The outcome goes with the last batch: the server records it only after the events.
  const bool with_outcome =
      outcome_ && !outcome_recorded_ && n == static_cast<int>(unacked_.size());
  if (with_outcome) {
    request.set_outcome(outcome_->outcome());
    request.set_outcome_message(outcome_->outcome_message());
    request.set_outcome_seq(outcome_->outcome_seq());
    request.set_wall_seconds(outcome_->wall_seconds());
    request.set_particle_steps(outcome_->particle_steps());
  }

  lock.unlock();
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + kCallDeadline);
  v1::ReportReply reply;
  const grpc::Status status = stub_->Report(&context, request, &reply);
  lock.lock();

  const bool refused = status.error_code() == grpc::StatusCode::PERMISSION_DENIED ||
                       status.error_code() == grpc::StatusCode::FAILED_PRECONDITION;
  if (refused) {
    if (!superseded_)
      log_.note(v1::LOG_LEVEL_ERROR,
                "the server refused this worker's report, which stops: " + status.error_message());
    superseded_ = true;
  } else if (status.ok()) {
    while (!unacked_.empty() && unacked_.front().seq <= reply.acknowledged_seq())
      unacked_.pop_front();
    if (sent_progress && progress_ &&
        progress_->SerializeAsString() == sent_progress->SerializeAsString())
      progress_.reset();
    if (with_outcome && reply.outcome_recorded()) outcome_recorded_ = true;
  }
  const bool stop = superseded_ || (status.ok() && reply.stop_requested());
  std::function<void()> on_stop;
  if (stop && !stop_called_) {
    stop_called_ = true;
    on_stop = on_stop_;
  }
  done_.notify_all();
  if (on_stop) {
    lock.unlock();
    on_stop();
    lock.lock();
  }
  // An outcome the server did not record yet is tried again after a pause, not at once.
  return status.ok() && !(with_outcome && !outcome_recorded_);
}

}  // namespace hotbed::server
