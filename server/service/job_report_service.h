#pragma once
// The receiving end of hotbed/v1/worker.proto: a hotbed-worker that runs a job on a cluster
// node reports its events, progress and outcome here, and they become the job's stored,
// streamed events exactly as if a worker inside the server had written them. Each report is
// checked against the job's current attempt and the SHA-256 of that attempt's worker token.
// Synchronous handlers: a report is a short SQLite transaction on one of gRPC's threads.

#include <functional>
#include <string>

#include "hotbed/v1/worker.grpc.pb.h"
#include "server/store/job_store.h"
#include "server/stream/stream_hub.h"

namespace hotbed::server {

class JobReportService final : public v1::JobReports::Service {
 public:
  /// Called with a SUCCEEDED attempt's measured throughput [particle-steps/s].
  using ThroughputSink = std::function<void(double)>;

  JobReportService(JobStore& store, StreamHub& hub, ThroughputSink on_succeeded = {});

  grpc::Status Report(grpc::ServerContext* context, const v1::ReportRequest* request,
                      v1::ReportReply* reply) override;

 private:
  /// Stores the attempt's outcome once every event before it is stored.
  grpc::Status record_outcome(const v1::ReportRequest& request, v1::ReportReply& reply);

  /// Stores and publishes an INFO LogLine event.
  void record_log_line(const std::string& id, const std::string& text);

  JobStore& store_;
  StreamHub& hub_;
  ThroughputSink on_succeeded_;
};

}  // namespace hotbed::server
