#pragma once
// The server's wall-time estimates (ValidateCase, DESIGN.md §5): the engine's cost model
// (sim/cost_model.h) calibrated on this machine and refined by the jobs it finishes.
//
// At start the model is read from DATA/cost_model.txt when it was calibrated on this machine;
// otherwise a background thread runs the calibration beds (a few seconds, at one thread and at
// the threads each job gets) and stores the result there. Until a model exists, estimates use
// the engine's built-in rates (sim::built_in_cost_model, measured on the project's reference
// machine), by phase and team as the calibrated model does. Every completed, unresumed job
// then folds its measured wall time into the model's correction, and the file is rewritten.
// Thread-safe.

#include <filesystem>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>

#include "hotbed/params/case_params.h"
#include "hotbed/sim/cost_model.h"
#include "hotbed/sim/run.h"

namespace hotbed::server {

class CostCalibration {
 public:
  /// Loads or (in the background) calibrates the model for jobs of `threads_per_job` threads.
  CostCalibration(std::filesystem::path data_dir, int threads_per_job);
  ~CostCalibration();
  CostCalibration(const CostCalibration&) = delete;
  CostCalibration& operator=(const CostCalibration&) = delete;

  /// Estimated wall seconds of a case with `particles` spheres on one worker: with the built-in
  /// rates while the model is not calibrated yet.
  std::optional<double> estimate(const params::CaseParams& p, std::int64_t particles) const;
  /// A job of `p` ran to its end from its start in `summary.wall_seconds`.
  void job_completed(const params::CaseParams& p, const sim::RunSummary& summary);
  /// The model now, if calibrated.
  std::optional<sim::CostModel> model() const;

 private:
  void calibrate_and_store(std::stop_token stop);
  void store_locked() const;

  std::filesystem::path file_;
  std::filesystem::path scratch_;
  int threads_per_job_;
  std::string machine_;
  mutable std::mutex mutex_;
  std::optional<sim::CostModel> model_;
  std::jthread calibration_;
};

}  // namespace hotbed::server
