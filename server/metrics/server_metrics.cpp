#include "server/metrics/server_metrics.h"

#include <prometheus/counter.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>
#include <prometheus/text_serializer.h>

#include <algorithm>
#include <vector>

#include "hotbed/v1/service.pb.h"
#include "server/events/newest_frame.h"
#include "server/queue/job_state.h"

namespace hotbed::server {

namespace {

using prometheus::ClientMetric;
using prometheus::MetricFamily;
using prometheus::MetricType;

MetricFamily gauge_family(const std::string& name, const std::string& help) {
  MetricFamily f;
  f.name = name;
  f.help = help;
  f.type = MetricType::Gauge;
  return f;
}

void add_gauge(MetricFamily& family, std::vector<ClientMetric::Label> labels, double value) {
  ClientMetric m;
  m.label = std::move(labels);
  m.gauge.value = value;
  family.metric.push_back(std::move(m));
}

}  // namespace

ServerMetrics::ServerMetrics(JobStore& store, StreamHub& hub)
    : store_(store), hub_(hub), registry_(std::make_shared<prometheus::Registry>()) {
  rpc_requests_ = &prometheus::BuildCounter()
                       .Name("hotbed_rpc_requests_total")
                       .Help("gRPC calls finished, by method and status code")
                       .Register(*registry_);
  rpc_duration_ = &prometheus::BuildHistogram()
                       .Name("hotbed_rpc_duration_seconds")
                       .Help("duration of gRPC calls (of streams: while open) [s]")
                       .Register(*registry_);
  dashboard_refused_ = &prometheus::BuildCounter()
                            .Name("hotbed_dashboard_refused_total")
                            .Help("dashboard connections its limits refused or closed, by reason")
                            .Register(*registry_);
  login_refused_ = &prometheus::BuildCounter()
                        .Name("hotbed_dashboard_login_refused_total")
                        .Help("dashboard tokens refused: unknown_token, or backoff (shut out)")
                        .Register(*registry_);
}

ServerMetrics::~ServerMetrics() = default;

void ServerMetrics::dashboard_refused(const std::string& reason) {
  dashboard_refused_->Add({{"reason", reason}}).Increment();
}

void ServerMetrics::login_refused(const std::string& reason) {
  login_refused_->Add({{"reason", reason}}).Increment();
}

void ServerMetrics::rpc_finished(const std::string& method, const std::string& code,
                                 double seconds) {
  rpc_requests_->Add({{"method", method}, {"code", code}}).Increment();
  static const prometheus::Histogram::BucketBoundaries kBuckets = {
      0.001, 0.003, 0.01, 0.03, 0.1, 0.3, 1, 3, 10, 30, 100, 300, 1000};
  rpc_duration_->Add({{"method", method}}, kBuckets).Observe(seconds);
}

std::string ServerMetrics::scrape(const std::optional<std::string>& owner) {
  std::vector<MetricFamily> families = registry_->Collect();

  MetricFamily jobs = gauge_family("hotbed_jobs", "jobs in each state, every owner");
  MetricFamily queue = gauge_family("hotbed_queue_length", "jobs QUEUED, every owner");
  if (auto counts = store_.count_by_state()) {
    for (const auto& [state, n] : *counts)
      add_gauge(jobs, {{"state", std::string(job_state_name(state))}}, static_cast<double>(n));
    add_gauge(queue, {}, static_cast<double>(counts->at(JobState::kQueued)));
  }
  families.push_back(std::move(jobs));
  families.push_back(std::move(queue));

  MetricFamily throughput = gauge_family("hotbed_job_particle_steps_per_second",
                                         "engine throughput of a RUNNING job [particle-steps/s]");
  MetricFamily simulated = gauge_family("hotbed_job_simulated_time_seconds",
                                        "simulated time a RUNNING job has reached [s]");
  MetricFamily agglomerates =
      gauge_family("hotbed_job_agglomerates", "agglomerates in a RUNNING job's newest frame");
  MetricFamily pressure = gauge_family("hotbed_job_pressure_drop_ratio",
                                       "pressure drop over the bed weight per area, newest frame");
  MetricFamily index = gauge_family("hotbed_job_defluidization_index",
                                    "defluidization index, 0 fluidized to 1, newest frame");
  // Present only while the newest frame expects the alarm within the forecast's horizon.
  MetricFamily forecast =
      gauge_family("hotbed_job_defluidization_forecast_seconds",
                   "simulated seconds from the newest frame to the expected defluidization alarm");
  MetricFamily forecast_low = gauge_family("hotbed_job_defluidization_forecast_low_seconds",
                                           "low end of the forecast's 80 % interval [s]");
  MetricFamily forecast_high = gauge_family("hotbed_job_defluidization_forecast_high_seconds",
                                            "high end of the forecast's 80 % interval [s]");
  if (auto running = store_.running_jobs()) {
    for (const JobRecord& job : *running) {
      if (owner && job.owner != *owner) continue;
      const std::vector<ClientMetric::Label> labels = {{"job_id", job.id}, {"name", job.name}};
      add_gauge(throughput, labels, job.progress.particle_steps_per_s);
      add_gauge(simulated, labels, job.progress.simulated_time_s);
      const auto frame = newest_frame(hub_, job.id);
      if (!frame) continue;
      add_gauge(agglomerates, labels, static_cast<double>(frame->agglomerate_count()));
      if (frame->has_pressure_drop_ratio())
        add_gauge(pressure, labels, frame->pressure_drop_ratio());
      if (frame->has_defluidization_index())
        add_gauge(index, labels, frame->defluidization_index());
      if (frame->has_defluidization_forecast_s()) {
        add_gauge(forecast, labels, frame->defluidization_forecast_s());
        add_gauge(forecast_low, labels, frame->defluidization_forecast_low_s());
        add_gauge(forecast_high, labels, frame->defluidization_forecast_high_s());
      }
    }
  }
  for (MetricFamily* f : {&throughput, &simulated, &agglomerates, &pressure, &index, &forecast,
                          &forecast_low, &forecast_high})
    families.push_back(std::move(*f));

  MetricFamily watch =
      gauge_family("hotbed_watch_streams", "open WatchJob and FetchArtifact streams");
  add_gauge(watch, {}, watch_streams_ ? watch_streams_() : 0);
  families.push_back(std::move(watch));
  MetricFamily dashboard =
      gauge_family("hotbed_dashboard_streams", "open dashboard event streams (browser pages)");
  add_gauge(dashboard, {}, dashboard_streams_.load());
  families.push_back(std::move(dashboard));
  MetricFamily connections =
      gauge_family("hotbed_dashboard_connections", "open dashboard connections, streams included");
  add_gauge(connections, {}, dashboard_connections_ ? dashboard_connections_() : 0);
  families.push_back(std::move(connections));
  return prometheus::TextSerializer().Serialize(families);
}

}  // namespace hotbed::server
