#pragma once
// hotbed.v1.SimulationService over the callback API (DESIGN.md §5, service.proto): a thin
// transport layer that maps requests onto the JobStore and the StreamHub and the store's
// errors onto gRPC status codes with google.rpc details. It does not run jobs: the workers
// claim what it queues (ServiceOptions::on_submit wakes them) and write the events it streams.

#include <grpcpp/grpcpp.h>

#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "hotbed/v1/service.grpc.pb.h"
#include "server/service/auth.h"
#include "server/service/service_context.h"

namespace hotbed::server {

class SimulationService final : public v1::SimulationService::CallbackService {
 public:
  /// `store` and `hub` outlive the service; `cancels` (may be null) reaches running jobs.
  SimulationService(JobStore& store, StreamHub& hub, CancelRegistry* cancels, Authenticator auth,
                    ServiceOptions options);
  /// Stops the executor. Call after the grpc::Server has shut down.
  ~SimulationService() override;

  /// Refuses new calls with UNAVAILABLE and ends every WatchJob stream with UNAVAILABLE (so
  /// that grpc::Server::Shutdown need not wait for them); idempotent.
  void begin_shutdown();

  /// Open WatchJob and FetchArtifact streams, every identity (for the metrics).
  int open_streams() { return ctx_.open_streams(); }

  grpc::ServerUnaryReactor* SubmitJob(grpc::CallbackServerContext* context,
                                      const v1::SubmitJobRequest* request,
                                      v1::Job* response) override;
  grpc::ServerUnaryReactor* GetJob(grpc::CallbackServerContext* context,
                                   const v1::GetJobRequest* request, v1::Job* response) override;
  grpc::ServerUnaryReactor* ListJobs(grpc::CallbackServerContext* context,
                                     const v1::ListJobsRequest* request,
                                     v1::ListJobsResponse* response) override;
  grpc::ServerUnaryReactor* CancelJob(grpc::CallbackServerContext* context,
                                      const v1::CancelJobRequest* request,
                                      v1::Job* response) override;
  grpc::ServerUnaryReactor* DeleteJob(grpc::CallbackServerContext* context,
                                      const v1::DeleteJobRequest* request,
                                      v1::DeleteJobResponse* response) override;
  grpc::ServerUnaryReactor* ValidateCase(grpc::CallbackServerContext* context,
                                         const v1::ValidateCaseRequest* request,
                                         v1::ValidateCaseResponse* response) override;
  grpc::ServerWriteReactor<v1::JobEvent>* WatchJob(grpc::CallbackServerContext* context,
                                                   const v1::WatchJobRequest* request) override;
  grpc::ServerWriteReactor<v1::ArtifactChunk>* FetchArtifact(
      grpc::CallbackServerContext* context, const v1::FetchArtifactRequest* request) override;
  grpc::ServerUnaryReactor* GetServerInfo(grpc::CallbackServerContext* context,
                                          const v1::GetServerInfoRequest* request,
                                          v1::ServerInfo* response) override;

 private:
  /// The caller's identity, or the UNAUTHENTICATED / UNAVAILABLE status to answer with.
  grpc::Status identify(grpc::CallbackServerContext* context, std::string& identity) const;
  /// Answers a unary call with `work()` run on ServiceContext::io, off gRPC's threads (it
  /// commits to SQLite, writes files or builds spheres); at once with `who` if that failed.
  grpc::ServerUnaryReactor* finish_on_io(grpc::CallbackServerContext* context,
                                         const grpc::Status& who,
                                         std::function<grpc::Status()> work);
  /// identify(), and PERMISSION_DENIED for a read-only token, naming `action` ("submit").
  grpc::Status identify_writer(grpc::CallbackServerContext* context, std::string& identity,
                               std::string_view action) const;

  grpc::Status submit(const std::string& owner, const v1::SubmitJobRequest& request,
                      v1::Job& response);
  grpc::Status list(const std::string& owner, const v1::ListJobsRequest& request,
                    v1::ListJobsResponse& response);
  grpc::Status cancel(const std::string& owner, const std::string& job_id, v1::Job& response);
  grpc::Status remove(const std::string& owner, const v1::DeleteJobRequest& request);
  grpc::Status validate(const std::string& owner, const v1::ValidateCaseRequest& request,
                        v1::ValidateCaseResponse& response);
  /// A valid case's start_state against what this server holds: a job of `owner` that has a
  /// final state (or will have one) made on the same bed; client paths are refused.
  void check_start_state(const std::string& owner, CaseCheck& check);
  grpc::Status info(const std::string& identity, v1::ServerInfo& response);

  /// The Job message of `record`, with its queue position while it is QUEUED.
  v1::Job job_message(const JobRecord& record, bool full);
  /// Stores a StateChange event for the job and announces it; closes the hub channel when
  /// `to` is terminal.
  void record_state_change(const std::string& job_id, v1::JobState from, v1::JobState to,
                           const std::string& message);
  /// Deletes a RUNNING job once its worker has stopped it (its hub channel closes).
  void remove_when_stopped(const std::string& owner, const std::string& job_id);

  Authenticator auth_;
  ServiceContext ctx_;
  std::mutex submit_mutex_;  ///< one submit at a time: a new job's first event is written once
  const std::chrono::system_clock::time_point start_time_;
};

}  // namespace hotbed::server
