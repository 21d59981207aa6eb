#pragma once
// The sending end of hotbed/v1/worker.proto, inside hotbed-worker: a JobEventSink that numbers
// the job's events 1, 2, 3, … and delivers them to hotbed-server from a thread of its own, so
// the engine never waits for the network. Events are kept until the server acknowledges them;
// while it is unreachable (restarting, a network cut) they are buffered and sent again, oldest
// first, with growing pauses, so the job's stream has neither a gap nor a duplicate. A reply
// that asks the worker to stop (the job was cancelled) or a refusal of its token (another
// attempt runs the job now) calls `on_stop` once.

#include <grpcpp/grpcpp.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "hotbed/v1/worker.grpc.pb.h"
#include "server/worker/job_event_sink.h"
#include "server/worker/job_log_file.h"

namespace hotbed::server {

struct ReportTarget {
  std::string server;  ///< HOST:PORT of hotbed-server
  std::shared_ptr<grpc::ChannelCredentials> credentials;
  std::string job_id;
  int attempt = 0;
  std::string token;
  std::string node;  ///< this host's name, reported with every call
};

class ReportClient : public JobEventSink {
 public:
  /// Longest pause between two tries while the server is unreachable.
  static constexpr auto kMaxBackoff = std::chrono::seconds(5);
  /// Events per Report call.
  static constexpr int kBatch = 128;

  ReportClient(ReportTarget target, JobLogFile& log, std::function<void()> on_stop);
  /// Ends the sending thread; what is not delivered by then is lost (call finish() first).
  ~ReportClient();
  ReportClient(const ReportClient&) = delete;
  ReportClient& operator=(const ReportClient&) = delete;

  void emit(std::string_view kind, const v1::JobEvent& event) override;
  void progress(const JobProgress& progress) override;
  void note(v1::LogLevel level, std::string_view text) override { log_.note(level, text); }

  /// Sends the outcome once every event is delivered, and waits for it to be recorded, at most
  /// `timeout`. True when recorded; false when the server stayed unreachable or the attempt
  /// was superseded.
  bool finish(v1::WorkerOutcome outcome, const std::string& message, double wall_seconds,
              std::int64_t particle_steps, std::chrono::steady_clock::duration timeout);

  /// Whether the server refused this attempt (another one runs the job).
  bool superseded() const;

 private:
  struct Pending {
    std::int64_t seq = 0;
    std::string kind;
    std::string payload;
  };
  void run();
  /// One Report call with what is pending; false when it failed and should be tried again.
  bool send_once(std::unique_lock<std::mutex>& lock);

  ReportTarget target_;
  JobLogFile& log_;
  std::function<void()> on_stop_;
  std::unique_ptr<v1::JobReports::Stub> stub_;

  mutable std::mutex mutex_;
  std::condition_variable work_;  ///< something to send, or quit
  std::condition_variable done_;  ///< something was acknowledged
  std::deque<Pending> unacked_;
  std::int64_t next_seq_ = 1;
  std::optional<v1::JobProgress> progress_;
  std::optional<v1::ReportRequest> outcome_;  ///< the outcome fields, once finish() is called
  bool outcome_recorded_ = false;
  bool superseded_ = false;
  bool stop_called_ = false;
  bool quit_ = false;
  std::thread thread_;  ///< last: starts once the members above exist
};

}  // namespace hotbed::server
