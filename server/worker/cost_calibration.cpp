#include "server/worker/cost_calibration.h"

#include <spdlog/spdlog.h>
#include <sys/resource.h>
#include <unistd.h>

#include <fstream>

#include "hotbed/core/file_text.h"
#include "hotbed/sim/dem_stepper.h"

namespace hotbed::server {

namespace fs = std::filesystem;

CostCalibration::CostCalibration(fs::path data_dir, int threads_per_job)
    : file_(data_dir / "cost_model.txt"),
      scratch_(data_dir / "calibration"),
      threads_per_job_(std::max(1, threads_per_job)),
      machine_(sim::machine_key()) {
  if (const auto text = read_file_text(file_)) {
    auto loaded = sim::parse_cost_model(*text, machine_);
    if (loaded) {
      model_ = std::move(*loaded);
      spdlog::info("event=cost_model_loaded file={} correction={:.3f} jobs={}", file_.string(),
                   model_->correction, model_->jobs_seen);
      return;
    }
    spdlog::info("event=cost_model_stale file={} reason=\"{}\"", file_.string(),
                 loaded.error().message);
  }
  calibration_ = std::jthread([this](std::stop_token stop) { calibrate_and_store(stop); });
}

// The jthread asks a running calibration to stop, then joins it: a shutdown does not wait.
CostCalibration::~CostCalibration() = default;

void CostCalibration::calibrate_and_store(std::stop_token stop) {
  // Below the jobs' priority: a job submitted meanwhile should not wait for the calibration.
  setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10);
  sim::CostModel model;
  // One thread, and the DEM team a job of the paper's bed gets.
  const int team = sim::DemStepper::threads_for(2000, threads_per_job_);
  for (int t : {1, team}) {
    if (!model.rates.empty() && model.rates.back().team == t) continue;
    auto rates = sim::calibrate(t, scratch_.string(), stop);
    if (!rates) {
      if (!stop.stop_requested())  // a shutdown during the calibration is no failure
        spdlog::warn("event=calibration_failed error=\"{}\"", rates.error().to_string());
      return;
    }
    model.rates.push_back(*rates);
    spdlog::info(
        "event=calibrated team={} dem_particle_steps_per_s={:.3g} "
        "full_particle_steps_per_s={:.3g}",
        t, 1.0 / rates->dem_seconds_per_step, 1.0 / rates->full_seconds_per_step);
  }
  std::lock_guard lock(mutex_);
  model_ = std::move(model);
  store_locked();
}

void CostCalibration::store_locked() const {
  const fs::path tmp = file_.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << sim::cost_model_text(*model_, machine_);
    if (!out) {
      spdlog::warn("event=cost_model_not_stored file={}", file_.string());
      return;
    }
  }
  std::error_code ec;
  fs::rename(tmp, file_, ec);
  if (ec)
    spdlog::warn("event=cost_model_not_stored file={} error=\"{}\"", file_.string(), ec.message());
}

std::optional<double> CostCalibration::estimate(const params::CaseParams& p,
                                                std::int64_t particles) const {
  std::lock_guard lock(mutex_);
  // Until this machine's own calibration is done, the engine's rates on the reference machine.
  static const sim::CostModel built_in = sim::built_in_cost_model();
  return sim::estimate_seconds(model_ ? *model_ : built_in,
                               sim::case_work(p, particles, threads_per_job_));
}

void CostCalibration::job_completed(const params::CaseParams& p, const sim::RunSummary& summary) {
  if (summary.steps <= 0 || summary.particle_steps <= 0) return;
  const std::int64_t particles = summary.particle_steps / summary.steps;
  std::lock_guard lock(mutex_);
  if (!model_) return;
  const double estimated =
      sim::estimate_seconds(*model_, sim::case_work(p, particles, threads_per_job_));
  sim::refine(*model_, estimated, summary.wall_seconds);
  store_locked();
}

std::optional<sim::CostModel> CostCalibration::model() const {
  std::lock_guard lock(mutex_);
  return model_;
}

}  // namespace hotbed::server
