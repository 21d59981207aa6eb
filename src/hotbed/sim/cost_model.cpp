#include "hotbed/sim/cost_model.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "hotbed/sim/dem_stepper.h"
#include "hotbed/sim/run.h"

namespace hotbed::sim {
namespace {

namespace fs = std::filesystem;

// Each calibration run: 10,000 steps of 1 µs, long enough that the first list build and the
// allocations are a small part of the time.
constexpr double kDemSeconds = 0.01, kFullSeconds = 0.01, kTimeStep = 1e-6;

// The calibration as this engine measured it on the project's 2-core machine, teams 1 and 2,
// the mean of two calibrations of 2026-12-21 [s per particle-step] (docs/performance.md, cost
// estimates).
constexpr double kBuiltInDemSeconds[2] = {6.64e-8, 4.80e-8};
constexpr double kBuiltInFullSeconds[2] = {7.43e-8, 5.56e-8};

}  // namespace

params::CaseParams calibration_case(bool full, const std::string& bed_csv) {
  params::CaseParams p;
  p.name = full ? "calibration (gas, heat, bridges)" : "calibration (DEM)";
  p.geometry.width = 0.03;
  p.geometry.height = 0.09;
  p.insertion.kind = params::InsertionKind::kFile;
  p.insertion.file = bed_csv;
  p.settling.enabled = false;
  p.gas.enabled = p.energy.enabled = p.bridges.enabled = full;
  p.gas.cells_x = 10;
  p.gas.cells_z = 30;
  p.gas.inlet_superficial_velocity = 0.9;
  p.gas.inlet_temperature = 403.15;
  p.numerics.dem_time_step = kTimeStep;
  p.numerics.cfd_time_step = 1e-4;
  p.numerics.duration = full ? kFullSeconds : kDemSeconds;
  p.output.stats_interval = p.numerics.duration;
  p.output.snapshot_interval = 0.0;
  p.output.checkpoint_interval = 0.0;
  return p;
}

namespace {

struct Quiet : Observer {};

Result<double> seconds_per_particle_step(const params::CaseParams& p, int team, const fs::path& dir,
                                         std::stop_token stop) {
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir, ec);
  if (ec) return Error{"calibration: cannot create " + dir.string() + ": " + ec.message()};
  RunOptions options;
  options.output_dir = dir;
  options.threads = team;
  Quiet quiet;
  auto summary = run(p, options, quiet, stop);
  fs::remove_all(dir, ec);
  if (!summary) return Error{"calibration run failed: " + summary.error().to_string()};
  if (summary->status == RunStatus::kStopped) return Error{"calibration stopped"};
  if (summary->particle_steps <= 0 || !(summary->wall_seconds > 0.0))
    return Error{"calibration run measured nothing"};
  return summary->wall_seconds / static_cast<double>(summary->particle_steps);
}

}  // namespace

CostModel built_in_cost_model() {
  // Seconds per particle-step, DEM only and full model (docs/performance.md, cost estimates).
  return CostModel{{CostRates{1, kBuiltInDemSeconds[0], kBuiltInFullSeconds[0]},
                    CostRates{2, kBuiltInDemSeconds[1], kBuiltInFullSeconds[1]}},
                   1.0,
                   0};
}

CostRates CostModel::at(int team) const {
  if (rates.empty()) return {};
  if (team <= rates.front().team) return rates.front();
  if (team >= rates.back().team) return rates.back();
  // Speed-up relative to the smallest team, linear in the team size between calibrated ones.
  for (std::size_t k = 1; k < rates.size(); ++k) {
    const CostRates& a = rates[k - 1];
    const CostRates& b = rates[k];
    if (team > b.team) continue;
    const double w = static_cast<double>(team - a.team) / static_cast<double>(b.team - a.team);
    const auto blend = [&](double ca, double cb) { return 1.0 / ((1.0 - w) / ca + w / cb); };
    return {team, blend(a.dem_seconds_per_step, b.dem_seconds_per_step),
            blend(a.full_seconds_per_step, b.full_seconds_per_step)};
  }
  return rates.back();
}

CaseWork case_work(const params::CaseParams& p, std::int64_t particles, int threads) {
  const double dt = p.numerics.dem_time_step;
  const std::int64_t settle = p.settling.enabled ? std::llround(p.settling.duration / dt) : 0;
  const std::int64_t run_steps = std::llround(p.numerics.duration / dt);
  CaseWork w;
  w.dem_particle_steps = particles * (settle + (p.gas.enabled ? 0 : run_steps));
  w.full_particle_steps = p.gas.enabled ? particles * run_steps : 0;
  w.team = DemStepper::threads_for(static_cast<std::size_t>(std::max<std::int64_t>(particles, 0)),
                                   resolve_threads(threads));
  return w;
}

double estimate_seconds(const CostModel& model, const CaseWork& work) {
  const CostRates r = model.at(work.team);
  return model.correction *
         (static_cast<double>(work.dem_particle_steps) * r.dem_seconds_per_step +
          static_cast<double>(work.full_particle_steps) * r.full_seconds_per_step);
}

Result<CostRates> calibrate(int team, const std::string& scratch_dir, std::stop_token stop) {
  CostRates r;
  r.team = team;
  const fs::path dir(scratch_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path bed = dir / "calibration_bed.csv";
  {
    std::ofstream out(bed, std::ios::trunc);
    out << calibration_bed_csv();
    if (!out) return Error{"calibration: cannot write " + bed.string()};
  }
  auto dem =
      seconds_per_particle_step(calibration_case(false, bed.string()), team, dir / "dem", stop);
  if (!dem) return dem.error();
  auto full =
      seconds_per_particle_step(calibration_case(true, bed.string()), team, dir / "full", stop);
  if (!full) return full.error();
  fs::remove(bed, ec);
  r.dem_seconds_per_step = *dem;
  r.full_seconds_per_step = *full;
  return r;
}

void refine(CostModel& model, double estimated_seconds, double measured_seconds) {
  // Short jobs are dominated by start-up and output: they say little about the rates.
  constexpr double kMinSeconds = 5.0, kWeight = 0.3;
  if (!(estimated_seconds > 0.0) || !(measured_seconds > kMinSeconds)) return;
  const double ratio = model.correction * measured_seconds / estimated_seconds;
  model.correction =
      model.jobs_seen == 0 ? ratio : (1.0 - kWeight) * model.correction + kWeight * ratio;
  ++model.jobs_seen;
}

std::string cost_model_text(const CostModel& model, const std::string& machine) {
  std::ostringstream out;
  out.precision(17);
  out << "# hotbed cost model: seconds per particle-step, DEM only and full model, by DEM team\n";
  out << "machine " << machine << "\n";
  for (const CostRates& r : model.rates)
    out << "rate " << r.team << " " << r.dem_seconds_per_step << " " << r.full_seconds_per_step
        << "\n";
  out << "correction " << model.correction << " " << model.jobs_seen << "\n";
  return out.str();
}

Result<CostModel> parse_cost_model(const std::string& text, const std::string& machine) {
  CostModel m;
  bool same_machine = false;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string key;
    fields >> key;
    if (key == "machine") {
      std::string rest;
      std::getline(fields, rest);
      same_machine = rest.size() > 1 && rest.substr(1) == machine;
    } else if (key == "rate") {
      CostRates r;
      if (!(fields >> r.team >> r.dem_seconds_per_step >> r.full_seconds_per_step) || r.team < 1 ||
          !(r.dem_seconds_per_step > 0.0) || !(r.full_seconds_per_step > 0.0))
        return Error{"cost model: bad line \"" + line + "\""};
      m.rates.push_back(r);
    } else if (key == "correction") {
      if (!(fields >> m.correction >> m.jobs_seen) || !(m.correction > 0.0))
        return Error{"cost model: bad line \"" + line + "\""};
    } else {
      return Error{"cost model: unknown line \"" + line + "\""};
    }
  }
  if (!same_machine) return Error{"cost model: calibrated on another machine"};
  if (m.rates.empty()) return Error{"cost model: no rates"};
  std::sort(m.rates.begin(), m.rates.end(),
            [](const CostRates& a, const CostRates& b) { return a.team < b.team; });
  return m;
}

std::string machine_key() {
  std::string cpu = "unknown cpu";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  return std::string(host) + " / " + cpu + " / " +
         std::to_string(std::thread::hardware_concurrency()) + " cores";
}

}  // namespace hotbed::sim
