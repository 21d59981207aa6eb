#pragma once
// --executor local: the server's own worker threads run the jobs (worker/worker_pool.h), with
// the cost model they calibrate (worker/cost_calibration.h). What hotbed-server always did.

#include <memory>

#include "server/executor/executor.h"
#include "server/queue/cancel_registry.h"
#include "server/store/job_store.h"
#include "server/stream/stream_hub.h"
#include "server/worker/cost_calibration.h"
#include "server/worker/worker_pool.h"

namespace hotbed::server {

class LocalExecutor final : public Executor {
 public:
  /// `options.on_completed` is set here (it feeds the cost model).
  LocalExecutor(JobStore& store, StreamHub& hub, CancelRegistry& cancels, WorkerOptions options);

  std::string name() const override { return "local"; }
  /// Every RUNNING job back to QUEUED (JobStore::requeue_running).
  Status recover() override;
  void start() override;
  void notify() override { pool_->notify(); }
  /// Running jobs checkpoint and stay RUNNING.
  void stop() override { pool_->stop(true); }
  double throughput() const override { return pool_->particle_steps_per_second(); }
  std::optional<double> wall_estimate(const params::CaseParams& params,
                                      std::int64_t particles) const override {
    return costs_->estimate(params, particles);
  }
  int threads_per_job() const override { return pool_->threads_per_job(); }

 private:
  JobStore& store_;
  std::unique_ptr<CostCalibration> costs_;  // declared first: outlives the pool's jobs
  std::unique_ptr<WorkerPool> pool_;
};

}  // namespace hotbed::server
