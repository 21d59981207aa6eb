#include "server/executor/slurm_commands.h"

#include <array>
#include <cstdio>

namespace hotbed::server {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() &&
         (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '\n'))
    s.remove_suffix(1);
  return s;
}

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

}  // namespace

std::string slurm_job_name(std::string_view job_id) { return "hotbed-" + std::string(job_id); }

std::string shell_quote(std::string_view text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

std::string batch_script(const SlurmOptions& options, const WorkerLaunch& launch) {
  std::string s = "#!/bin/sh\n";
  s += "# hotbed job " + launch.job_id + ", attempt " + std::to_string(launch.attempt) +
       ", written by hotbed-server\n";
  s += "exec " + shell_quote(options.worker.string());
  const auto arg = [&](std::string_view flag, std::string_view value) {
    s += " \\\n  " + std::string(flag) + " " + shell_quote(value);
  };
  arg("--server", options.report_address);
  arg("--job", launch.job_id);
  arg("--attempt", std::to_string(launch.attempt));
  arg("--job-dir", launch.job_dir.string());
  arg("--token-file", launch.token_file.string());
  arg("--threads", std::to_string(options.threads_per_job));
  if (!launch.start_state.empty()) {
    arg("--start-state", launch.start_state.string());
    arg("--start-state-source", launch.start_state_source);
  }
  if (launch.skip_frames_through >= 0) {
    char wall[32];
    std::snprintf(wall, sizeof wall, "%.17g", launch.earlier_wall_seconds);
    arg("--skip-frames-through", std::to_string(launch.skip_frames_through));
    arg("--earlier-wall-seconds", wall);
  }
  if (!options.worker_tls_ca.empty()) arg("--tls-ca", options.worker_tls_ca);
  return s + "\n";
}

std::vector<std::string> sbatch_command(const SlurmOptions& options, const WorkerLaunch& launch,
                                        const std::filesystem::path& script) {
  std::vector<std::string> c = {
      options.sbatch, "--parsable", "--job-name=" + slurm_job_name(launch.job_id),
      "--chdir=" + launch.job_dir.string(),
      "--output=" + (launch.job_dir / "slurm-%j.out").string(), "--nodes=1", "--ntasks=1",
      "--cpus-per-task=" + std::to_string(options.threads_per_job),
      "--signal=B:USR1@" + std::to_string(options.signal_lead_s),
      // hotbed decides what follows a lost job, from its checkpoint.
      "--no-requeue"};
  if (!options.partition.empty()) c.push_back("--partition=" + options.partition);
  if (!options.account.empty()) c.push_back("--account=" + options.account);
  if (!options.time_limit.empty()) c.push_back("--time=" + options.time_limit);
  for (const std::string& extra : options.extra_sbatch) c.push_back(extra);
  c.push_back(script.string());
  return c;
}

std::optional<std::string> parse_sbatch_job_id(std::string_view out) {
  std::string_view line = trim(out);
  if (const auto nl = line.rfind('\n'); nl != std::string_view::npos) line = line.substr(nl + 1);
  line = trim(line.substr(0, line.find(';')));
  if (!all_digits(line)) return std::nullopt;
  return std::string(line);
}

bool is_transient_slurm_error(std::string_view err) {
  constexpr std::array<std::string_view, 5> kTransient = {
      "Unable to contact slurm controller", "Socket timed out", "temporarily unavailable",
      "Slurm temporarily unable", "Zero Bytes were transmitted"};
  for (std::string_view t : kTransient)
    if (err.find(t) != std::string_view::npos) return true;
  return false;
}

std::vector<std::string> squeue_command(const SlurmOptions& options) {
  return {options.squeue, "--noheader", "--states=all", "--user=" + options.user,
          "--format=%i|%T|%N|%j"};
}

std::vector<QueueEntry> parse_squeue(std::string_view out) {
  std::vector<QueueEntry> entries;
  while (!out.empty()) {
    const auto nl = out.find('\n');
    const std::string_view line = trim(out.substr(0, nl));
    out = nl == std::string_view::npos ? std::string_view{} : out.substr(nl + 1);
    std::array<std::string_view, 4> fields;
    std::string_view rest = line;
    bool complete = true;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const auto bar = rest.find('|');
      if (i + 1 < fields.size() && bar == std::string_view::npos) {
        complete = false;
        break;
      }
      fields[i] = trim(rest.substr(0, bar));
      rest = bar == std::string_view::npos ? std::string_view{} : rest.substr(bar + 1);
    }
    if (!complete || !all_digits(fields[0]) || fields[1].empty()) continue;
    // squeue shows "(null)" or "n/a" for the node of a job that has none.
    std::string node(fields[2]);
    if (node == "(null)" || node == "n/a") node.clear();
    entries.push_back(
        {std::string(fields[0]), std::string(fields[1]), node, std::string(fields[3])});
  }
  return entries;
}

bool slurm_state_ended(std::string_view state) {
  constexpr std::array<std::string_view, 11> kEnded = {
      "COMPLETED", "FAILED",        "CANCELLED",    "TIMEOUT",  "NODE_FAIL", "PREEMPTED",
      "BOOT_FAIL", "OUT_OF_MEMORY", "SPECIAL_EXIT", "DEADLINE", "REVOKED"};
  for (std::string_view e : kEnded)
    if (state == e) return true;
  return false;
}

std::vector<std::string> scancel_command(const SlurmOptions& options, const std::string& slurm_id) {
  return {options.scancel, slurm_id};
}

}  // namespace hotbed::server
