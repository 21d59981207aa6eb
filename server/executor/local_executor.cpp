#include "server/executor/local_executor.h"

#include <spdlog/spdlog.h>

namespace hotbed::server {

LocalExecutor::LocalExecutor(JobStore& store, StreamHub& hub, CancelRegistry& cancels,
                             WorkerOptions options)
    : store_(store) {
  // Jobs report to the cost model, which exists before the pool starts.
  options.on_completed = [this](const params::CaseParams& p, const sim::RunSummary& s) {
    costs_->job_completed(p, s);
  };
  pool_ = std::make_unique<WorkerPool>(store, hub, cancels, std::move(options));
  costs_ = std::make_unique<CostCalibration>(store.data_dir(), pool_->threads_per_job());
}

Status LocalExecutor::recover() {
  auto requeued = store_.requeue_running();
  if (!requeued) return Error{requeued.error().to_string()};
  for (const auto& job : *requeued) spdlog::info("event=requeued job={}", job.id);
  return {};
}

void LocalExecutor::start() {
  pool_->start();
  spdlog::info("event=workers_started workers={} threads_per_job={}", pool_->workers(),
               pool_->threads_per_job());
}

}  // namespace hotbed::server
