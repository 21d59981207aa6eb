// hotbed-server: the simulation service (DESIGN.md §5). Wiring only: flags, the job store, the
// worker pool where this build has one, the gRPC server with health checking and reflection,
// and a graceful shutdown on SIGINT/SIGTERM.

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "hotbed/io/hdf5_file.h"
#include "server/queue/cancel_registry.h"
#include "server/service/auth.h"
#include "server/service/simulation_service.h"
#include "server/store/job_store.h"
#include "server/stream/stream_hub.h"
#include "server/worker/cost_calibration.h"
#include "server/worker/worker_pool.h"

namespace {

using namespace hotbed::server;
namespace params = hotbed::params;
namespace sim = hotbed::sim;

constexpr const char* kServiceName = "hotbed.v1.SimulationService";

struct Flags {
  std::string listen = "127.0.0.1:50051";
  std::string data = "./hotbed-data";
  int threads = 0;
  int max_concurrent = 1;
  std::string tokens;
  std::string tls_cert;
  std::string tls_key;
  CaseLimits limits;
  double heartbeat_s = 10.0;
  double shutdown_grace_s = 10.0;
};

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The worker pool that runs the jobs, started after requeue_running() and before the service.
class Workers {
 public:
  Workers(JobStore& store, StreamHub& hub, CancelRegistry& cancels, const Flags& flags) {
    WorkerOptions options;
    options.total_threads = flags.threads;
    options.max_concurrent = flags.max_concurrent;
    // Jobs report to the cost model, which exists before the pool starts.
    options.on_completed = [this](const params::CaseParams& p, const sim::RunSummary& s) {
      costs_->job_completed(p, s);
    };
    pool_ = std::make_unique<WorkerPool>(store, hub, cancels, options);
    costs_ = std::make_unique<CostCalibration>(flags.data, pool_->threads_per_job());
    pool_->start();
    spdlog::info("event=workers_started workers={} threads_per_job={}", pool_->workers(),
                 pool_->threads_per_job());
  }

  /// Wakes idle workers (ServiceOptions::on_submit).
  void notify() { pool_->notify(); }

  /// Measured throughput [particle-steps/s] (ServiceOptions::throughput).
  double throughput() const { return pool_->particle_steps_per_second(); }

  /// The cost model's estimate of a case [s] (ServiceOptions::wall_estimate).
  std::optional<double> wall_estimate(const params::CaseParams& p, std::int64_t particles) const {
    return costs_->estimate(p, particles);
  }

  /// Stops the workers; running jobs checkpoint and stay RUNNING, to resume at the next start.
  void stop() { pool_->stop(true); }

 private:
  std::unique_ptr<CostCalibration> costs_;  // declared first: outlives the pool's jobs
  std::unique_ptr<WorkerPool> pool_;
};

int serve(const Flags& flags) {
  // Tokens: required off loopback, optional on it.
  Authenticator auth = Authenticator::local();
  if (!flags.tokens.empty()) {
    auto loaded = Authenticator::from_file(flags.tokens);
    if (!loaded) {
      spdlog::error("event=bad_tokens_file error=\"{}\"", loaded.error().to_string());
      return 2;
    }
    auth = std::move(*loaded);
  } else if (!is_loopback_address(flags.listen)) {
    spdlog::error("event=refused listen={} msg=\"a non-loopback address needs --tokens FILE\"",
                  flags.listen);
    return 2;
  }
  if (!is_loopback_address(flags.listen) && flags.tls_cert.empty()) {
    spdlog::warn(
        "event=plaintext_tokens listen={} msg=\"tokens travel unencrypted; use "
        "--tls-cert and --tls-key off loopback\"",
        flags.listen);
  }
  if (flags.tls_cert.empty() != flags.tls_key.empty()) {
    spdlog::error("event=refused msg=\"--tls-cert and --tls-key go together\"");
    return 2;
  }
  std::shared_ptr<grpc::ServerCredentials> credentials = grpc::InsecureServerCredentials();
  if (!flags.tls_cert.empty()) {
    const auto cert = read_file(flags.tls_cert);
    const auto key = read_file(flags.tls_key);
    if (!cert || !key) {
      spdlog::error("event=refused msg=\"cannot read --tls-cert {} or --tls-key {}\"",
                    flags.tls_cert, flags.tls_key);
      return 2;
    }
    grpc::SslServerCredentialsOptions ssl;
    ssl.pem_key_cert_pairs.push_back({*key, *cert});
    credentials = grpc::SslServerCredentials(ssl);
  }

  auto opened = JobStore::open(flags.data);
  if (!opened) {
    spdlog::error("event=store_failed data={} error=\"{}\"", flags.data,
                  opened.error().to_string());
    return 1;
  }
  JobStore& store = **opened;
  if (auto requeued = store.requeue_running()) {
    for (const auto& job : *requeued) spdlog::info("event=requeued job={}", job.id);
  } else {
    spdlog::error("event=requeue_failed error=\"{}\"", requeued.error().to_string());
    return 1;
  }
  if (auto orphans = store.remove_orphan_dirs(); orphans && *orphans > 0) {
    spdlog::info("event=orphan_dirs_removed count={}", *orphans);
  }

  StreamHub hub;
  CancelRegistry cancels;
  Workers workers(store, hub, cancels, flags);

  ServiceOptions options;
  options.limits = flags.limits;
  options.threads = flags.threads;
  options.max_concurrent = flags.max_concurrent;
  options.tls = !flags.tls_cert.empty();
  options.heartbeat_interval =
      std::chrono::milliseconds(static_cast<std::int64_t>(flags.heartbeat_s * 1000.0));
  options.on_submit = [&workers] { workers.notify(); };
  options.throughput = [&workers] { return workers.throughput(); };
  options.wall_estimate = [&workers](const params::CaseParams& p, std::int64_t particles) {
    return workers.wall_estimate(p, particles);
  };
  SimulationService service(store, hub, &cancels, std::move(auth), std::move(options));

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort(flags.listen, credentials, &port);
  builder.RegisterService(&service);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (!server || port == 0) {
    spdlog::error("event=listen_failed listen={}", flags.listen);
    workers.stop();
    return 1;
  }
  if (auto* health = server->GetHealthCheckService()) {
    health->SetServingStatus(kServiceName, true);
    health->SetServingStatus("", true);
  }
  spdlog::info("event=serving listen={} port={} data={} tokens={} tls={}", flags.listen, port,
               flags.data, !flags.tokens.empty(), !flags.tls_cert.empty());

  // SIGINT/SIGTERM: blocked everywhere (threads inherit the mask), taken by sigwait here.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  int signal_number = 0;
  sigwait(&signals, &signal_number);
  spdlog::info("event=shutdown signal={}", signal_number);

  if (auto* health = server->GetHealthCheckService()) {
    health->SetServingStatus(kServiceName, false);
    health->SetServingStatus("", false);
  }
  service.begin_shutdown();
  server->Shutdown(
      std::chrono::system_clock::now() +
      std::chrono::milliseconds(static_cast<std::int64_t>(flags.shutdown_grace_s * 1000.0)));
  server->Wait();
  workers.stop();
  spdlog::info("event=stopped");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  hotbed::io::skip_hdf5_cleanup_at_exit();
  // Block the shutdown signals before any thread starts, so that only sigwait() sees them.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  Flags flags;
  CLI::App app{"hotbed-server: runs hotbed cases as jobs over gRPC"};
  app.add_option("--listen", flags.listen, "HOST:PORT to listen on")->capture_default_str();
  app.add_option("--data", flags.data, "data directory (job store and job files)")
      ->capture_default_str();
  app.add_option("--threads", flags.threads, "engine threads shared by the jobs; 0: every core")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--max-concurrent", flags.max_concurrent, "jobs run at once")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--tokens", flags.tokens, "tokens file: `token identity` per line")
      ->check(CLI::ExistingFile);
  app.add_option("--tls-cert", flags.tls_cert, "PEM certificate chain")->check(CLI::ExistingFile);
  app.add_option("--tls-key", flags.tls_key, "PEM private key")->check(CLI::ExistingFile);
  app.add_option("--max-particles", flags.limits.max_particles, "spheres per case; 0: no limit")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--max-simulated-time", flags.limits.max_simulated_time_s,
                 "settling plus duration per case [s]; 0: no limit")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--max-dem-steps", flags.limits.max_dem_steps,
                 "DEM steps of settling plus duration per case; 0: no limit")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--max-cells", flags.limits.max_cells, "gas cells per case; 0: no limit")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--max-output-bytes", flags.limits.max_output_bytes,
                 "estimated artifact bytes per case; 0: no limit")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--max-queued-jobs", flags.limits.max_queued_jobs,
                 "jobs QUEUED at once; 0: no limit")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--heartbeat", flags.heartbeat_s, "idle WatchJob heartbeat interval [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--shutdown-grace", flags.shutdown_grace_s,
                 "how long calls may finish at shutdown [s]")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  spdlog::set_pattern("%Y-%m-%dT%H:%M:%S.%fZ level=%l %v", spdlog::pattern_time_type::utc);
  return serve(flags);
}
