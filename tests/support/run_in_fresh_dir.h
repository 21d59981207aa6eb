#pragma once
// The setup the end-to-end tests share: a case through sim::run into a fresh directory (removed
// first), on `threads` engine threads, reporting to `observer`.

#include <filesystem>

#include "hotbed/sim/run.h"

namespace hotbed::test_support {

inline Result<sim::RunSummary> run_in_fresh_dir(const params::CaseParams& p,
                                                const std::filesystem::path& dir, int threads,
                                                sim::Observer& observer) {
  std::filesystem::remove_all(dir);
  sim::RunOptions options;
  options.output_dir = dir;
  options.threads = threads;
  return sim::run(p, options, observer);
}

inline Result<sim::RunSummary> run_in_fresh_dir(const params::CaseParams& p,
                                                const std::filesystem::path& dir, int threads = 1) {
  sim::Observer quiet;
  return run_in_fresh_dir(p, dir, threads, quiet);
}

/// The case run into `dir` as it is (nothing removed), from the checkpoint `restart` when
/// given, quietly, on `threads` engine threads.
inline Result<sim::RunSummary> run_in_dir(const params::CaseParams& p,
                                          const std::filesystem::path& dir, int threads,
                                          const std::filesystem::path& restart = {}) {
  sim::Observer quiet;
  sim::RunOptions options;
  options.output_dir = dir;
  options.threads = threads;
  options.restart_from = restart;
  options.case_json = "{}";
  return sim::run(p, options, quiet);
}

}  // namespace hotbed::test_support
