// hotbed-server: the simulation service (DESIGN.md §5). Wiring only: flags, the job store, the
// executor that runs the jobs (here or on a Slurm cluster), the gRPC server with health
// checking, reflection and the workers' report service, and a graceful shutdown on
// SIGINT/SIGTERM.

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>
#include <pwd.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <csignal>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "hotbed/core/file_text.h"
#include "hotbed/io/hdf5_file.h"
#include "server/dashboard/dashboard_server.h"
#include "server/executor/local_executor.h"
#include "server/executor/slurm_executor.h"
#include "server/metrics/rpc_metrics_interceptor.h"
#include "server/metrics/server_metrics.h"
#include "server/queue/cancel_registry.h"
#include "server/service/auth.h"
#include "server/service/job_report_service.h"
#include "server/service/simulation_service.h"
#include "server/store/job_store.h"
#include "server/stream/stream_hub.h"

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
  std::string http;  // the dashboard's HOST:PORT; empty: none
  HttpLimits http_limits;
  double http_request_timeout_s = 10.0;
  std::string executor = "local";
  SlurmOptions slurm;
  double slurm_poll_s = 2.0;
};

// This program's own directory, where hotbed-worker is installed beside it.
std::filesystem::path own_directory() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path{} : exe.parent_path();
}

// Every open page holds a socket: take the hard limit on descriptors, not the soft one (often
// 1024, fewer than the dashboard's streams and connections together).
void raise_descriptor_limit() {
  rlimit limit{};
  if (getrlimit(RLIMIT_NOFILE, &limit) == 0 && limit.rlim_cur < limit.rlim_max) {
    limit.rlim_cur = limit.rlim_max;
    setrlimit(RLIMIT_NOFILE, &limit);
  }
}

// The name of the user this server runs as (whose Slurm jobs it follows).
std::string user_name() {
  if (const passwd* pw = getpwuid(geteuid()); pw != nullptr) return pw->pw_name;
  return std::to_string(geteuid());
}

/// The executor that --executor names.
std::unique_ptr<Executor> make_executor(JobStore& store, StreamHub& hub, CancelRegistry& cancels,
                                        const Flags& flags) {
  if (flags.executor == "slurm") {
    SlurmOptions slurm = flags.slurm;
    slurm.threads_per_job = std::max(1, flags.threads);
    if (slurm.worker.empty()) slurm.worker = own_directory() / "hotbed-worker";
    if (slurm.worker_tls_ca.empty()) slurm.worker_tls_ca = flags.tls_cert;
    if (slurm.user.empty()) slurm.user = user_name();
    return std::make_unique<SlurmExecutor>(store, hub, cancels, std::move(slurm));
  }
  WorkerOptions options;
  options.total_threads = flags.threads;
  options.max_concurrent = flags.max_concurrent;
  return std::make_unique<LocalExecutor>(store, hub, cancels, std::move(options));
}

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
  if (!flags.http.empty() && !is_loopback_address(flags.http) && flags.tokens.empty()) {
    spdlog::error("event=refused http={} msg=\"a non-loopback --http address needs --tokens FILE\"",
                  flags.http);
    return 2;
  }
  if (flags.tls_cert.empty() != flags.tls_key.empty()) {
    spdlog::error("event=refused msg=\"--tls-cert and --tls-key go together\"");
    return 2;
  }
  std::shared_ptr<grpc::ServerCredentials> credentials = grpc::InsecureServerCredentials();
  if (!flags.tls_cert.empty()) {
    const auto cert = hotbed::read_file_text(flags.tls_cert);
    const auto key = hotbed::read_file_text(flags.tls_key);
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
  StreamHub hub;
  CancelRegistry cancels;

  // The executor takes over what the last server left RUNNING before any call is served.
  std::unique_ptr<Executor> executor = make_executor(store, hub, cancels, flags);
  auto* slurm = dynamic_cast<SlurmExecutor*>(executor.get());
  if (auto recovered = executor->recover(); !recovered.ok()) {
    spdlog::error("event=recover_failed error=\"{}\"", recovered.error().to_string());
    return 1;
  }
  if (auto orphans = store.remove_orphan_dirs(); orphans && *orphans > 0) {
    spdlog::info("event=orphan_dirs_removed count={}", *orphans);
  }

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort(flags.listen, credentials, &port);
  ServerMetrics metrics(store, hub);
  std::vector<std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>> counting;
  counting.push_back(std::make_unique<RpcMetricsInterceptorFactory>(metrics));
  builder.experimental().SetInterceptorCreators(std::move(counting));
  JobReportService reports(store, hub, [slurm](double throughput) {
    if (slurm != nullptr) slurm->record_throughput(throughput);
  });
  builder.RegisterService(&reports);
  ServiceOptions options;

  options.limits = flags.limits;
  options.threads = flags.threads;
  options.max_concurrent = flags.max_concurrent;
  options.executor = executor->name();
  options.tls = !flags.tls_cert.empty();
  options.heartbeat_interval =
      std::chrono::milliseconds(static_cast<std::int64_t>(flags.heartbeat_s * 1000.0));
  Executor* runs = executor.get();
  options.on_submit = [runs] { runs->notify(); };
  options.throughput = [runs] { return runs->throughput(); };
  options.wall_estimate = [runs](const params::CaseParams& p, std::int64_t particles) {
    return runs->wall_estimate(p, particles);
  };
  raise_descriptor_limit();
  DashboardServer dashboard(store, hub, auth, metrics, flags.http_limits);
  SimulationService service(store, hub, &cancels, std::move(auth), std::move(options));
  metrics.count_watch_streams_with([&service] { return service.open_streams(); });
  builder.RegisterService(&service);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (!server || port == 0) {
    spdlog::error("event=listen_failed listen={}", flags.listen);
    return 1;
  }
  // Workers on the nodes report to the port now bound (the listen address may name port 0).
  if (slurm != nullptr && flags.slurm.report_address.empty())
    slurm->set_report_address(flags.listen.substr(0, flags.listen.rfind(':')) + ":" +
                              std::to_string(port));
  executor->start();
  if (!flags.http.empty()) {
    auto http_port = dashboard.start(flags.http);
    if (!http_port.ok()) {
      spdlog::error("event=listen_failed error=\"{}\"", http_port.error().to_string());
      server->Shutdown();
      executor->stop();
      return 1;
    }
    spdlog::info("event=dashboard url=http://{}:{}/", flags.http.substr(0, flags.http.rfind(':')),
                 *http_port);
  }
  if (auto* health = server->GetHealthCheckService()) {
    health->SetServingStatus(kServiceName, true);
    health->SetServingStatus("", true);
  }
  spdlog::info("event=serving listen={} port={} data={} tokens={} tls={} executor={}", flags.listen,
               port, flags.data, !flags.tokens.empty(), !flags.tls_cert.empty(), executor->name());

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
  dashboard.stop();
  service.begin_shutdown();
  server->Shutdown(
      std::chrono::system_clock::now() +
      std::chrono::milliseconds(static_cast<std::int64_t>(flags.shutdown_grace_s * 1000.0)));
  server->Wait();
  executor->stop();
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
  app.add_option("--threads", flags.threads,
                 "engine threads shared by the jobs; 0: every core (with --executor slurm: "
                 "threads, and cores, of each job; 0: 1)")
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
  app.add_option("--http", flags.http,
                 "HOST:PORT of the dashboard and /metrics (e.g. 127.0.0.1:8080); off by default");
  app.add_option("--http-max-streams", flags.http_limits.max_streams,
                 "dashboard event streams open at once, all identities (beyond: 503)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--http-max-streams-per-identity", flags.http_limits.max_streams_per_identity,
                 "dashboard event streams open at once per identity (beyond: 429)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--http-max-connections", flags.http_limits.max_other_connections,
                 "dashboard connections that are not event streams (beyond: 503 at once)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--http-request-timeout", flags.http_request_timeout_s,
                 "seconds a dashboard request may take to arrive whole, and a kept-alive "
                 "connection may stay idle [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--executor", flags.executor,
                 "where jobs run: local (worker threads here) or slurm (sbatch to a cluster)")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->capture_default_str();
  app.add_option("--slurm-partition", flags.slurm.partition, "sbatch --partition");
  app.add_option("--slurm-account", flags.slurm.account, "sbatch --account");
  app.add_option("--slurm-time-limit", flags.slurm.time_limit,
                 "sbatch --time of each attempt, e.g. 2:00:00 (a job longer than that resumes "
                 "in a new Slurm job)");
  app.add_option("--slurm-sbatch-option", flags.slurm.extra_sbatch,
                 "one more sbatch option, e.g. --slurm-sbatch-option=--qos=long (repeatable)")
      ->allow_extra_args(false);
  app.add_option("--slurm-signal-lead", flags.slurm.signal_lead_s,
                 "seconds before the time limit at which the worker checkpoints [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--slurm-worker", flags.slurm.worker,
                 "hotbed-worker as the nodes see it; default: beside hotbed-server");
  app.add_option("--slurm-report-address", flags.slurm.report_address,
                 "HOST:PORT at which the nodes reach this server; default: the listen address");
  app.add_option("--slurm-worker-ca", flags.slurm.worker_tls_ca,
                 "PEM roots the workers check this server's certificate with; default: "
                 "--tls-cert");
  app.add_option("--slurm-poll", flags.slurm_poll_s, "how often squeue is asked [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--slurm-max-failed-attempts", flags.slurm.max_failed_attempts,
                 "attempts in a row lost without progress before a job fails")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  flags.http_limits.request_timeout =
      std::chrono::milliseconds(static_cast<std::int64_t>(flags.http_request_timeout_s * 1000.0));
  flags.slurm.poll_interval =
      std::chrono::milliseconds(static_cast<std::int64_t>(flags.slurm_poll_s * 1000.0));
  spdlog::set_pattern("%Y-%m-%dT%H:%M:%S.%fZ level=%l %v", spdlog::pattern_time_type::utc);
  return serve(flags);
}
