#pragma once
// --executor slurm: each job attempt is a Slurm job that runs hotbed-worker on a node
// (server/node/), which reports back over gRPC (service/job_report_service.h). The server
// stays the front door: the queue, the stream, the alarms and the fetch are the same.
//
// One thread here does all the talking to Slurm, every poll_interval or when woken:
//  - claims QUEUED jobs, prepares each (case.json, start state), writes a worker token and a
//    batch script into its directory and submits it with sbatch, recording the Slurm job id;
//  - scancels the Slurm job of a job that was cancelled (the worker checkpoints on SIGTERM and
//    reports STOPPED, which the report service turns into CANCELLED);
//  - asks squeue for the server user's jobs: a RUNNING job whose Slurm job is gone without an
//    outcome (node failure, kill -9, the time-limit signal) goes back to the queue and resumes
//    from its checkpoint in a new Slurm job; after max_failed_attempts such attempts in a row
//    without progress it fails, naming the Slurm job's output file.
// A server restart reattaches (recover()): the RUNNING jobs whose Slurm jobs still run are
// followed again, not submitted a second time.

#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <stop_token>
#include <string>
#include <thread>

#include "server/executor/command.h"
#include "server/executor/executor.h"
#include "server/executor/slurm_commands.h"
#include "server/queue/cancel_registry.h"
#include "server/store/job_store.h"
#include "server/stream/stream_hub.h"
#include "server/worker/throughput_average.h"

namespace hotbed::server {

class SlurmExecutor final : public Executor {
 public:
  /// How long one sbatch, squeue or scancel may take.
  static constexpr auto kCommandLimit = std::chrono::seconds(30);

  SlurmExecutor(JobStore& store, StreamHub& hub, CancelRegistry& cancels, SlurmOptions options);
  ~SlurmExecutor() override;
  SlurmExecutor(const SlurmExecutor&) = delete;
  SlurmExecutor& operator=(const SlurmExecutor&) = delete;

  std::string name() const override { return "slurm"; }
  Status recover() override;
  void start() override;
  void notify() override;
  /// Stops talking to Slurm; the Slurm jobs run on, to be reattached at the next start.
  void stop() override;
  double throughput() const override { return throughput_.value(); }
  std::optional<double> wall_estimate(const params::CaseParams&, std::int64_t) const override {
    return std::nullopt;
  }
  int threads_per_job() const override { return options_.threads_per_job; }

  /// HOST:PORT the workers report to, when options.report_address was empty; before start().
  void set_report_address(std::string address) { options_.report_address = std::move(address); }

  /// A worker's SUCCEEDED attempt ran at this throughput [particle-steps/s].
  void record_throughput(double particle_steps_per_second) {
    throughput_.add(particle_steps_per_second);
  }

 private:
  struct Tracked {
    std::string owner;
    std::string slurm_id;
    std::string node;
    std::int64_t step_at_launch = 0;  ///< to tell a lost attempt that made progress
    int missing_polls = 0;            ///< polls in a row that did not list the Slurm job
    bool cancel_sent = false;
    std::unique_ptr<std::stop_callback<std::function<void()>>> on_cancel;
  };

  void loop();
  void submit_queued();
  void launch(const JobRecord& job);
  void poll();
  void lost(const std::string& id, const JobRecord& job, const std::string& how);
  void send_cancels();
  void track(const JobRecord& job, const std::string& slurm_id);
  void forget(const std::string& id);
  CommandResult slurm(const std::vector<std::string>& command);

  JobStore& store_;
  StreamHub& hub_;
  CancelRegistry& cancels_;
  SlurmOptions options_;

  std::map<std::string, Tracked> tracked_;  ///< by job id; the loop's (and recover()'s) alone
  std::map<std::string, int> failed_attempts_;
  std::chrono::steady_clock::time_point submit_after_{};  ///< after an unreachable controller

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool woken_ = false;
  bool stopping_ = false;
  std::set<std::string> cancel_asked_;  ///< set by the cancel callbacks, taken by the loop
  ThroughputAverage throughput_;
  std::thread thread_;
};

}  // namespace hotbed::server
