#pragma once
// Runs a program (sbatch, squeue, scancel) and collects what it prints, with a time limit, so
// that a hung Slurm controller cannot hang the server. The program is found on PATH; no shell
// is involved, so arguments need no quoting.

#include <chrono>
#include <string>
#include <vector>

namespace hotbed::server {

struct CommandResult {
  bool started = false;    ///< the program could be run at all
  bool timed_out = false;  ///< killed after the time limit
  int exit_code = -1;      ///< its exit status; -1 when it did not exit normally
  std::string out;         ///< standard output
  std::string err;         ///< standard error (or why it could not start)

  bool ok() const { return started && !timed_out && exit_code == 0; }
  /// "sbatch exited 1: <stderr>" and the like, for messages.
  std::string describe(const std::string& program) const;
};

/// Runs argv[0] with the other arguments and waits at most `limit`.
CommandResult run_command(const std::vector<std::string>& argv, std::chrono::milliseconds limit);

}  // namespace hotbed::server
