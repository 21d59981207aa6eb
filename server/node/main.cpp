// hotbed-worker: runs one attempt of one hotbed-server job on a cluster node (DESIGN.md §5,
// docs/operations.md). The server's Slurm executor writes the job's case.json and this
// attempt's token into the job's directory on the shared file system and submits a batch
// script that execs this program. It runs the case there (resuming from checkpoint.h5 when an
// earlier attempt left one), writes results and checkpoints beside it, and reports events,
// progress and the outcome to the server over gRPC (report_client.h).
//
// SIGUSR1 (Slurm's --signal before the time limit), SIGTERM (scancel, preemption) and SIGINT
// stop the run after a checkpoint; the outcome STOPPED lets the server resume the job in a new
// attempt, or end it CANCELLED. Exit status: 0 when the outcome was recorded (SUCCEEDED or
// STOPPED), 1 when the run FAILED, 2 for bad flags, 3 when the server could not be told.

#include <grpcpp/grpcpp.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stop_token>
#include <string>
#include <thread>

#include "hotbed/case/case_loader.h"
#include "hotbed/case/to_params.h"
#include "hotbed/core/file_text.h"
#include "hotbed/io/hdf5_file.h"
#include "hotbed/sim/run.h"
#include "server/node/report_client.h"
#include "server/worker/job_events.h"
#include "server/worker/job_log_file.h"
#include "server/worker/job_observer.h"
#include "server/worker/job_preparation.h"

namespace {

namespace fs = std::filesystem;
using namespace hotbed::server;
namespace sim = hotbed::sim;
namespace casefile = hotbed::casefile;

struct Flags {
  std::string server;
  std::string job_id;
  int attempt = 1;
  std::string job_dir;
  std::string token_file;
  int threads = 1;
  std::string start_state;
  std::string start_state_source;
  std::int64_t skip_frames_through = -1;
  double earlier_wall_seconds = 0.0;
  std::string tls_ca;
  double deliver_timeout_s = 600.0;
};

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

// The node's name as Slurm knows it, else the host name.
std::string node_name() {
  if (const char* slurm = std::getenv("SLURMD_NODENAME"); slurm && *slurm) return slurm;
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) return "unknown";
  return host;
}

// The stop signals, taken by a thread of their own: each asks the run to stop (once).
class StopSignals {
 public:
  StopSignals() {
    sigemptyset(&set_);
    for (int s : {SIGUSR1, SIGTERM, SIGINT}) sigaddset(&set_, s);
    pthread_sigmask(SIG_BLOCK, &set_, nullptr);
  }
  void listen() {
    std::thread([this] {
      int signal_number = 0;
      while (sigwait(&set_, &signal_number) == 0) {
        received_.store(signal_number);
        source_.request_stop();
      }
    }).detach();
  }
  std::stop_source& source() { return source_; }
  /// The signal that stopped the run, e.g. "SIGUSR1"; empty when none came.
  std::string received() const {
    switch (received_.load()) {
      case SIGUSR1:
        return "SIGUSR1";
      case SIGTERM:
        return "SIGTERM";
      case SIGINT:
        return "SIGINT";
      default:
        return "";
    }
  }

 private:
  sigset_t set_;
  std::stop_source source_;
  std::atomic<int> received_{0};
};

int work(const Flags& flags, StopSignals& signals) {
  const fs::path dir = flags.job_dir;
  const auto token = hotbed::read_file_text(flags.token_file);
  if (!token) {
    std::fprintf(stderr, "hotbed-worker: --token-file %s cannot be read\n",
                 flags.token_file.c_str());
    return 2;
  }
  std::shared_ptr<grpc::ChannelCredentials> credentials = grpc::InsecureChannelCredentials();
  if (!flags.tls_ca.empty()) {
    const auto ca = hotbed::read_file_text(flags.tls_ca);
    if (!ca) {
      std::fprintf(stderr, "hotbed-worker: --tls-ca %s cannot be read\n", flags.tls_ca.c_str());
      return 2;
    }
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = *ca;
    credentials = grpc::SslCredentials(ssl);
  }

  JobLogFile log(dir / kJobLogName);
  ReportTarget target{flags.server,  credentials,     flags.job_id,
                      flags.attempt, trimmed(*token), node_name()};
  ReportClient client(target, log, [&signals] { signals.source().request_stop(); });
  const auto deliver_within = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(flags.deliver_timeout_s));
  const auto fail = [&](const std::string& message) {
    client.note(hotbed::v1::LOG_LEVEL_ERROR, message);
    return client.finish(hotbed::v1::WORKER_OUTCOME_FAILED, message, 0.0, 0, deliver_within) ? 1
                                                                                             : 3;
  };

  const auto case_text = hotbed::read_file_text(dir / kJobCaseName);
  if (!case_text) return fail((dir / kJobCaseName).string() + " cannot be read on " + target.node);
  auto spec = casefile::parse_case(*case_text, casefile::CaseFormat::kJson, kJobCaseName);
  if (!spec.ok()) return fail(spec.error().to_string());
  auto params = casefile::to_params(*spec, dir);
  if (!params.ok()) return fail(params.error().to_string());

  sim::RunOptions options;
  options.output_dir = dir;
  options.threads = flags.threads;
  options.case_json = *case_text;
  std::error_code ec;
  if (fs::exists(dir / kJobCheckpointName, ec)) {
    options.restart_from = dir / kJobCheckpointName;
  } else if (!flags.start_state.empty()) {
    options.start_state = flags.start_state;
    options.start_state_source = flags.start_state_source;
  }

  client.log("attempt " + std::to_string(flags.attempt) + " on node " + target.node +
             (options.restart_from.empty() ? "" : ", resuming from its checkpoint"));
  client.log("running on " + std::to_string(flags.threads) + " engine thread" +
             (flags.threads == 1 ? "" : "s"));
  JobObserver observer(client, EarlierRuns{flags.skip_frames_through, flags.earlier_wall_seconds});
  auto summary = sim::run(*params, options, observer, signals.source().get_token());
  observer.flush();

  if (client.superseded()) return 3;  // another attempt owns the job; it reports
  if (!summary.ok()) return fail(summary.error().to_string());
  const std::string where = run_end_text(*summary);
  const bool completed = summary->status == sim::RunStatus::kCompleted;
  const std::string signal = signals.received();
  const bool recorded =
      completed ? client.finish(hotbed::v1::WORKER_OUTCOME_SUCCEEDED, "finished at " + where,
                                summary->wall_seconds, summary->particle_steps, deliver_within)
                : client.finish(hotbed::v1::WORKER_OUTCOME_STOPPED,
                                (signal.empty() ? "asked to stop" : signal) + " at " + where +
                                    ", checkpoint written",
                                0.0, 0, deliver_within);
  if (!recorded)
    std::fprintf(stderr, "hotbed-worker: the server at %s was not told the outcome in %g s\n",
                 flags.server.c_str(), flags.deliver_timeout_s);
  return recorded ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  hotbed::io::skip_hdf5_cleanup_at_exit();
  StopSignals signals;  // before any thread starts, so that every thread blocks them

  Flags flags;
  CLI::App app{"hotbed-worker: runs one attempt of a hotbed-server job on this node"};
  app.add_option("--server", flags.server, "HOST:PORT of hotbed-server")->required();
  app.add_option("--job", flags.job_id, "the job id")->required();
  app.add_option("--attempt", flags.attempt, "the attempt this worker runs")
      ->check(CLI::PositiveNumber)
      ->required();
  app.add_option("--job-dir", flags.job_dir, "the job's directory (shared file system)")
      ->check(CLI::ExistingDirectory)
      ->required();
  app.add_option("--token-file", flags.token_file, "this attempt's worker token")->required();
  app.add_option("--threads", flags.threads, "engine threads")->check(CLI::PositiveNumber);
  app.add_option("--start-state", flags.start_state, "checkpoint a new run starts from");
  app.add_option("--start-state-source", flags.start_state_source, "where it came from");
  app.add_option("--skip-frames-through", flags.skip_frames_through,
                 "frames up to this step were stored by earlier attempts");
  app.add_option("--earlier-wall-seconds", flags.earlier_wall_seconds,
                 "wall time of the earlier attempts [s]")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--tls-ca", flags.tls_ca, "PEM roots to check the server's certificate")
      ->check(CLI::ExistingFile);
  app.add_option("--deliver-timeout", flags.deliver_timeout_s,
                 "how long to wait for the server to take the outcome [s]")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  signals.listen();
  return work(flags, signals);
}
