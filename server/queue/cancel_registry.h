#pragma once
// Cancel tokens of the running jobs. A worker registers its job before calling
// sim::run(params, options, observer, token); CancelJob and server shutdown ask it to stop
// through here. The registry does not know why a job stops: a worker tells a cancel from a
// shutdown by the store's cancel_requested flag (JobStore::cancel sets it).

#include <cstddef>
#include <map>
#include <mutex>
#include <stop_token>
#include <string>

namespace hotbed::server {

/// One std::stop_source per running job, keyed by job id. Thread-safe.
class CancelRegistry {
 public:
  /// Tracks a job that is about to run and returns the token for sim::run. One worker runs a
  /// job at a time, so adding an id already present returns the token it already has.
  std::stop_token add(const std::string& job_id);

  /// Asks the job's worker to stop. False when no worker here runs that job (not started yet,
  /// already finished, or never claimed): the store's cancel flag then covers it.
  bool request_stop(const std::string& job_id);

  /// Asks every registered job to stop (server shutdown); returns how many were asked.
  std::size_t request_stop_all();

  /// Forgets a job once its worker has returned from sim::run.
  void remove(const std::string& job_id);

  /// Whether a worker here has registered the job.
  bool contains(const std::string& job_id) const;

  /// Whether a stop has been requested for a registered job (false when not registered).
  bool stop_requested(const std::string& job_id) const;

  /// How many jobs are registered.
  std::size_t size() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::stop_source> sources_;
};

}  // namespace hotbed::server
