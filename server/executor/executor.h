#pragma once
// How hotbed-server runs its jobs (DESIGN.md §5), chosen at start with --executor: inside the
// server's own process (local_executor.h, the default) or as Slurm jobs on a cluster
// (slurm_executor.h). Either one claims QUEUED jobs from the JobStore and makes every outcome
// a stored state with its events; the service and the engine do not know which one runs a job.
// A cancel reaches the executor through the CancelRegistry, as it always has.

#include <cstdint>
#include <optional>
#include <string>

#include "hotbed/core/error.h"
#include "hotbed/params/case_params.h"

namespace hotbed::server {

class Executor {
 public:
  virtual ~Executor() = default;

  /// "local" or "slurm".
  virtual std::string name() const = 0;

  /// Once, before start(): takes over the jobs a previous server left RUNNING (the local
  /// executor puts them back in the queue to resume from their checkpoints; the Slurm
  /// executor reattaches to those still on the cluster).
  virtual Status recover() = 0;

  /// Starts claiming jobs.
  virtual void start() = 0;

  /// A job was queued: look at the queue now.
  virtual void notify() = 0;

  /// Server shutdown: stops claiming. Local jobs checkpoint and stay RUNNING, to resume at the
  /// next start; Slurm jobs run on and are reattached then.
  virtual void stop() = 0;

  /// Measured throughput of one job [particle-steps/s]; 0 while unknown.
  virtual double throughput() const = 0;

  /// The cost model's wall-time estimate [s] of a case with `particles` spheres; nullopt when
  /// there is none.
  virtual std::optional<double> wall_estimate(const params::CaseParams& params,
                                              std::int64_t particles) const = 0;

  /// Engine threads a job runs with.
  virtual int threads_per_job() const = 0;
};

}  // namespace hotbed::server
