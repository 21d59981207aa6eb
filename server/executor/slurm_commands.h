#pragma once
// What the Slurm executor says to Slurm and reads back (slurm_executor.h), as plain functions
// of their inputs: the batch script that execs hotbed-worker, the sbatch, squeue and scancel
// command lines, and the parsing of their output. sbatch rather than slurmrestd: every Slurm
// site has the commands, with the site's authentication (munge) already in place, where
// slurmrestd is an optional daemon with tokens of its own.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hotbed::server {

/// The server's --slurm-* flags.
struct SlurmOptions {
  std::string partition;                  ///< --partition; empty: the cluster's default
  std::string account;                    ///< --account; empty: the user's default
  std::string time_limit;                 ///< --time, as Slurm reads it ("2:00:00"); empty: default
  std::vector<std::string> extra_sbatch;  ///< more sbatch options, one argument each
  /// Seconds before the time limit at which Slurm sends SIGUSR1, so the worker checkpoints
  /// and the job is resumed in a new Slurm job (--signal=B:USR1@N).
  int signal_lead_s = 120;
  std::filesystem::path worker;  ///< hotbed-worker as the nodes see it
  std::string report_address;    ///< HOST:PORT of this server as the nodes reach it
  std::string worker_tls_ca;     ///< PEM roots the workers check the server with; empty: plaintext
  int threads_per_job = 1;       ///< engine threads, and --cpus-per-task
  std::chrono::milliseconds poll_interval{2000};  ///< how often squeue is asked
  /// Attempts in a row that end without an outcome and without progress before the job fails.
  int max_failed_attempts = 3;
  std::string user;  ///< whose jobs squeue lists (the server's user)
  std::string sbatch = "sbatch";
  std::string squeue = "squeue";
  std::string scancel = "scancel";
};

/// One attempt of one job, as the batch script starts it.
struct WorkerLaunch {
  std::string job_id;
  int attempt = 1;
  std::filesystem::path job_dir;
  std::filesystem::path token_file;
  std::filesystem::path start_state;  ///< empty: none
  std::string start_state_source;
  std::int64_t skip_frames_through = -1;  ///< last frame step stored by earlier attempts
  double earlier_wall_seconds = 0.0;
};

/// The Slurm job name of a hotbed job: "hotbed-j-…", so a server can find its jobs again.
std::string slurm_job_name(std::string_view job_id);

/// `text` quoted for /bin/sh.
std::string shell_quote(std::string_view text);

/// The batch script: a shell that execs hotbed-worker (so Slurm's signals reach the worker).
std::string batch_script(const SlurmOptions& options, const WorkerLaunch& launch);

/// `sbatch --parsable …  SCRIPT`.
std::vector<std::string> sbatch_command(const SlurmOptions& options, const WorkerLaunch& launch,
                                        const std::filesystem::path& script);

/// The job id in `sbatch --parsable` output ("123" or "123;cluster"); nullopt when absent.
std::optional<std::string> parse_sbatch_job_id(std::string_view out);

/// Whether sbatch's refusal is the controller being out of reach (try again later) rather
/// than a refusal of the job (a bad partition, account or limit).
bool is_transient_slurm_error(std::string_view err);

/// One line of squeue.
struct QueueEntry {
  std::string slurm_id;
  std::string state;  ///< e.g. PENDING, RUNNING, COMPLETED
  std::string node;   ///< empty while pending
  std::string name;
};

/// squeue listing every job of options.user, in every state Slurm still remembers.
std::vector<std::string> squeue_command(const SlurmOptions& options);

/// squeue's output, one entry per well-formed line ("%i|%T|%N|%j").
std::vector<QueueEntry> parse_squeue(std::string_view out);

/// Whether a job in this Slurm state will not run again (COMPLETED, FAILED, CANCELLED,
/// TIMEOUT, NODE_FAIL, …); PENDING, RUNNING, COMPLETING and the like are not.
bool slurm_state_ended(std::string_view state);

/// `scancel ID`.
std::vector<std::string> scancel_command(const SlurmOptions& options, const std::string& slurm_id);

}  // namespace hotbed::server
