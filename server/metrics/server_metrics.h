#pragma once
// hotbed-server's Prometheus metrics, served as text at the dashboard's /metrics
// (prometheus-cpp's registry and serializer; deploy/prometheus/ has the rules):
//
//   hotbed_jobs{state}                                   gauge   jobs per state, every owner
//   hotbed_queue_length                                  gauge   QUEUED jobs
//   hotbed_job_particle_steps_per_second{job_id,name}    gauge   per RUNNING job: throughput
//   hotbed_job_simulated_time_seconds{job_id,name}       gauge   simulated time reached [s]
//   hotbed_job_agglomerates{job_id,name}                 gauge   agglomerates, latest frame
//   hotbed_job_pressure_drop_ratio{job_id,name}          gauge   ΔP / (W/A), latest frame
//   hotbed_job_defluidization_index{job_id,name}         gauge   0 … 1, latest frame
//   hotbed_rpc_requests_total{method,code}               counter finished gRPC calls
//   hotbed_rpc_duration_seconds{method}                  histogram their duration [s]
//   hotbed_watch_streams                                 gauge   open WatchJob/FetchArtifact
//   hotbed_dashboard_streams                             gauge   open dashboard event streams
//   hotbed_dashboard_connections                         gauge   open dashboard connections
//   hotbed_dashboard_refused_total{reason}               counter connections the limits refused
//                                                                or closed (http_limits.h)
//   hotbed_dashboard_login_refused_total{reason}         counter wrong tokens (unknown_token)
//                                                                and attempts shut out (backoff)
//
// The per-job series are read at scrape time, from the store (progress) and the StreamHub's
// newest frame of each job; they cover the jobs of one identity when the scrape is made with
// its token (nothing of another identity is shown), every job otherwise. Thread-safe.

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "server/store/job_store.h"
#include "server/stream/stream_hub.h"

namespace prometheus {
class Registry;
template <typename T>
class Family;
class Counter;
class Histogram;
}  // namespace prometheus

namespace hotbed::server {

class ServerMetrics {
 public:
  ServerMetrics(JobStore& store, StreamHub& hub);
  ~ServerMetrics();
  ServerMetrics(const ServerMetrics&) = delete;
  ServerMetrics& operator=(const ServerMetrics&) = delete;

  /// A gRPC call of `method` ("/hotbed.v1.SimulationService/SubmitJob") ended with `code`.
  void rpc_finished(const std::string& method, const std::string& code, double seconds);
  /// Where the open watch and fetch streams are counted (ServiceContext).
  void count_watch_streams_with(std::function<int()> count) { watch_streams_ = std::move(count); }
  /// A dashboard event stream opened (+1) or closed (−1).
  void dashboard_stream(int change) { dashboard_streams_ += change; }
  /// Where the dashboard's open connections are counted (DashboardServer).
  void count_dashboard_connections_with(std::function<int()> count) {
    dashboard_connections_ = std::move(count);
  }
  /// The dashboard's limits refused or closed a connection: streams_full,
  /// identity_streams_full, connections_full, request_timeout, slow_reader,
  /// out_of_descriptors.
  void dashboard_refused(const std::string& reason);
  /// A dashboard login or bearer token was refused: unknown_token, backoff.
  void login_refused(const std::string& reason);

  /// Everything, in the Prometheus text format; per-job series of `owner`'s jobs (nullopt:
  /// every job).
  std::string scrape(const std::optional<std::string>& owner);

 private:
  JobStore& store_;
  StreamHub& hub_;
  std::shared_ptr<prometheus::Registry> registry_;
  prometheus::Family<prometheus::Counter>* rpc_requests_;
  prometheus::Family<prometheus::Histogram>* rpc_duration_;
  prometheus::Family<prometheus::Counter>* dashboard_refused_;
  prometheus::Family<prometheus::Counter>* login_refused_;
  std::function<int()> watch_streams_;
  std::function<int()> dashboard_connections_;
  std::atomic<int> dashboard_streams_{0};
};

}  // namespace hotbed::server
