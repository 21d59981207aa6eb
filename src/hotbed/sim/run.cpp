#include "hotbed/sim/run.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <vector>

#include "hotbed/bodies/multisphere_merge.h"
#include "hotbed/bodies/rigid_integration.h"
#include "hotbed/core/sha256.h"
#include "hotbed/core/timer.h"
#include "hotbed/io/results_writer.h"
#include "hotbed/particles/insertion.h"
#include "hotbed/sim/case_validation.h"
#include "hotbed/sim/checkpoint.h"
#include "hotbed/sim/dem_stepper.h"
#include "hotbed/sim/elutriation.h"
#include "hotbed/sim/gas_coupling.h"
#include "hotbed/stats/frame_columns.h"
#include "hotbed/stats/log_histogram.h"
#include "hotbed/stats/temperature_profiles.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace hotbed::sim {

namespace {

constexpr const char* kCheckpointName = "checkpoint.h5";

// Steps between two events of period `interval` [s]; 0 when the event is off.
std::int64_t steps_per(double interval, double dt) {
  if (interval <= 0.0) return 0;
  return std::max<std::int64_t>(1, std::llround(interval / dt));
}

// The schedule of one run in whole DEM steps.
struct Schedule {
  std::int64_t settle_steps = 0;
  std::int64_t bridge_steps = 0;  ///< the first step in which bridges grow
  std::int64_t total_steps = 0;
  std::int64_t stats_every = 0;
  std::int64_t snapshot_every = 0;
  std::int64_t checkpoint_every = 0;
  std::int64_t cfd_every = 0;       ///< DEM sub-steps per CFD step
  std::int64_t pressure_every = 0;  ///< CFD steps per ΔP sample; 0: none

  static Schedule of(const params::CaseParams& p) {
    const double dt = p.numerics.dem_time_step;
    Schedule s;
    s.cfd_every = std::max<std::int64_t>(1, std::llround(p.numerics.cfd_time_step / dt));
    if (p.output.pressure_sample_interval > 0.0)
      s.pressure_every = std::max<std::int64_t>(
          1, std::llround(p.output.pressure_sample_interval / p.numerics.cfd_time_step));
    s.settle_steps = p.settling.enabled ? std::llround(p.settling.duration / dt) : 0;
    s.bridge_steps = s.settle_steps + std::llround(p.bridges.start_delay / dt);
    s.total_steps = s.settle_steps + std::llround(p.numerics.duration / dt);
    s.stats_every = steps_per(p.output.stats_interval, dt);
    s.snapshot_every = steps_per(p.output.snapshot_interval, dt);
    s.checkpoint_every = steps_per(p.output.checkpoint_interval, dt);
    return s;
  }
  static bool due(std::int64_t step, std::int64_t every) { return every > 0 && step % every == 0; }
};

// The frame's scalar columns as one row of /timeseries/ (stats/frame_columns.h).
io::TimeseriesRow timeseries_row(const stats::FrameStats& f) {
  io::TimeseriesRow row;
  for (const stats::FrameColumn& column : stats::frame_columns()) {
    const auto value = column.get(f);
    if (!value) continue;
    if (std::holds_alternative<std::int64_t>(*value))
      row.add(std::string(column.name), std::get<std::int64_t>(*value));
    else
      row.add(std::string(column.name), std::get<double>(*value));
  }
  return row;
}

// Everything one call of run() holds.
class Runner {
 public:
  Runner(const params::CaseParams& p, const RunOptions& o, Observer& observer, int threads)
      : p_(p),
        options_(o),
        observer_(observer),
        threads_(threads),
        schedule_(Schedule::of(p)),
        state_(Vec3::Zero(), Vec3(p.geometry.width, p.geometry.thickness, p.geometry.height),
               p.numerics.neighbor_skin),
        stepper_(p, threads) {
    if (p.gas.enabled) gas_.emplace(p);
  }

  Result<RunSummary> execute(std::stop_token stop);

 private:
  Status start_fresh();
  Status start_from_checkpoint();
  /// A new run on an earlier run's state (params.start_state): its own clock, frames, ledger.
  Status start_from_state();
  /// The checkpoint the case starts from; empty: a fresh insertion.
  Result<std::filesystem::path> start_state_path() const;
  /// Whether the state's gas field lies on this case's grid (restart or start state `path`).
  Status check_gas_grid(const std::filesystem::path& path);
  /// Bodies present at the start keep no rotation in the translation-only model.
  void freeze_bodies();
  Status emit_frame();
  /// Writes the ΔP samples taken since the last call to results.h5.
  Status flush_pressure_samples();
  Status write_snapshot();
  Status checkpoint();
  Status finish(RunStatus status);
  int phase() const {
    return state_.step <= schedule_.settle_steps && schedule_.settle_steps ? 0 : 1;
  }
  /// The gas flows once settling is over (and not at all in a case without gas).
  bool gas_flows() const { return gas_ && state_.step >= schedule_.settle_steps; }
  /// Simulated time since gas-on [s] (negative while settling).
  double since_gas_on() const {
    return static_cast<double>(state_.step - schedule_.settle_steps) * p_.numerics.dem_time_step;
  }
  /// One DEM step, preceded by a CFD step at the start of each CFD interval.
  Status advance();
  /// The frame's fluidization statistics, in a case with gas.
  std::optional<stats::BedStats> bed_stats();
  /// Raises an alarm when the index rises through the threshold (re-armed below kAlarmRearm).
  void watch_defluidization(const stats::Defluidization& d);
  /// The energy accounting of a case with heat, as results.h5 root attributes [J]: enthalpy in
  /// through the distributor and out through the outlet, heat to the particles, the heat they
  /// took in the current CFD step (which the gas gives up in the next one), and the change of
  /// the gas and particle enthalpies since gas-on: in − out = both changes − pending.
  std::vector<std::pair<std::string, double>> energy_accounting() const;
  /// The frame's log-binned distributions: contact_time (contacts ended since the last frame),
  /// agglomerate_mass (bodies by mass, 1e-7 … 1e-3 kg), and with bridges cohesion_force (the
  /// bridged contacts now, `cohesion`) and repulsion_force (f_rep,max of those judged since).
  /// What was counted belongs to this frame: the pending lists start afresh.
  void add_distributions(stats::FrameStats& f, const std::vector<double>& cohesion);
  /// The frame's vertical profiles, in a case with gas.
  void add_profiles(stats::FrameStats& f) const;
  /// Appends the frame to results.h5: its timeseries row, profiles and distributions.
  Status write_frame(const stats::FrameStats& f);

  const params::CaseParams& p_;
  const RunOptions& options_;
  Observer& observer_;
  int threads_;
  Schedule schedule_;
  SimulationState state_;
  DemStepper stepper_;
  std::optional<GasCoupling> gas_;
  std::optional<io::ResultsWriter> results_;
  WallTimer timer_;
  double output_seconds_ = 0.0;  ///< in statistics frames, snapshots and checkpoints
  std::int64_t start_step_ = 0;
  std::int64_t last_frame_step_ = -1;
  std::vector<double> pressure_times_, pressure_drops_;  ///< ΔP samples not yet written
};

Status Runner::start_fresh() {
  if (Status s = particles::insert_particles(p_, state_.particles); !s.ok()) return s;
  for (std::size_t g = 0; g < p_.agglomerates.glue_groups.size(); ++g) {
    auto merged = bodies::glue(state_.bodies, state_.particles, p_.agglomerates.glue_groups[g]);
    if (!merged.ok())
      return Error{"agglomerates.glue[" + std::to_string(g) + "]: " + merged.error().message};
    state_.merge_energy_loss += merged->energy_lost;
  }
  freeze_bodies();
  stepper_.prepare(state_);
  if (gas_) gas_->allocate(state_);
  auto writer = io::ResultsWriter::create(
      options_.output_dir, io::RunInfo{HOTBED_VERSION, options_.case_json, p_.seed, threads_, {}});
  if (!writer.ok()) return writer.error();
  results_.emplace(std::move(*writer));
  if (Status s = emit_frame(); !s.ok()) return s;
  if (schedule_.snapshot_every > 0) return write_snapshot();
  return {};
}

Status Runner::start_from_checkpoint() {
  auto info = read_checkpoint(options_.restart_from, state_);
  if (!info.ok()) return info.error();
  if (gas_) {
    if (Status s = check_gas_grid(options_.restart_from); !s.ok()) return s;
    if (gas_->has_energy()) gas_->restore_ledger(state_.energy_ledger);
  }
  const std::size_t n = state_.particles.size();
  if (DemStepper::threads_for(n, info->threads) != DemStepper::threads_for(n, threads_))
    observer_.on_log("checkpoint written with " + std::to_string(info->threads) +
                     " threads, continuing with " + std::to_string(threads_) +
                     ": results will differ in round-off from an uninterrupted run");
  auto writer =
      io::ResultsWriter::resume(options_.output_dir, state_.frames_written,
                                state_.snapshots_written, state_.pressure_samples_written);
  if (!writer.ok()) return writer.error();
  results_.emplace(std::move(*writer));
  last_frame_step_ = state_.step;
  return {};
}

Status Runner::check_gas_grid(const std::filesystem::path& path) {
  const gas::GasGrid& grid = gas_->solver().grid();
  if (state_.gas.grid.nx != grid.nx || state_.gas.grid.ny != grid.ny ||
      state_.gas.grid.nz != grid.nz || state_.gas.pressure.size() != grid.cells() ||
      state_.gas.u.size() != grid.x_faces() || state_.gas.v.size() != grid.y_faces() ||
      state_.gas.w.size() != grid.z_faces())
    return Error{path.string() +
                 ": the checkpoint holds no gas field on this case's grid (gas.cells_x " +
                 std::to_string(grid.nx) + ", gas.cells_y " + std::to_string(grid.ny) +
                 ", gas.cells_z " + std::to_string(grid.nz) + ")"};
  state_.gas.grid = grid;
  return {};
}

void Runner::freeze_bodies() {
  if (stepper_.rotation() != bodies::BodyRotation::kFrozen) return;
  for (std::size_t b = 0; b < state_.bodies.size(); ++b)
    state_.merge_energy_loss += bodies::freeze_rotation(state_.bodies, state_.particles, b);
}

Result<std::filesystem::path> Runner::start_state_path() const {
  const params::StartStateParams& from = p_.start_state;
  if (!options_.start_state.empty()) return options_.start_state;
  if (!from.checkpoint_path.empty()) return std::filesystem::path(from.checkpoint_path);
  if (!from.job_id.empty())
    return Error{"start_state.job_id: \"" + from.job_id +
                 "\" names a job of a server; only that server can start from it (run it "
                 "there, or give the job's checkpoint.h5 as start_state.checkpoint_path)"};
  return std::filesystem::path();
}

Status Runner::start_from_state() {
  auto path = start_state_path();
  if (!path.ok()) return path.error();
  const std::optional<std::string> digest = sha256_file(*path);
  if (!digest)
    return Error{"start_state: cannot read \"" + path->string() + "\"",
                 {{"start_state", "no readable checkpoint at " + path->string()}}};
  auto info = read_checkpoint(*path, state_);
  if (!info.ok()) return Error{"start_state: " + info.error().message};
  // The case describes every sphere of the start, those that have left through the top too.
  const long long described = params::described_particles(p_.insertion);
  const long long held = static_cast<long long>(state_.particles.size() + state_.elutriated.size());
  if (described >= 0 && held != described)
    return Error{
        "start_state: " + path->string() + " holds " + std::to_string(held) +
            " spheres, the case describes " + std::to_string(described),
        {{"particles", "must describe the start state's " + std::to_string(held) + " spheres"}}};
  const double source_time = state_.time;
  const std::int64_t source_step = state_.step;
  // This run's own clock, frames, counters and energy ledger; the state itself stays.
  state_.step = 0;
  state_.time = 0.0;
  state_.frames_written = 0;
  state_.snapshots_written = 0;
  state_.merge_energy_loss = 0.0;
  state_.sintered_pairs = 0;
  state_.alarm_armed = true;
  state_.pressure_window = {};
  state_.forecast_fit = {};
  state_.ended_contact_times.clear();
  state_.judged_repulsion.clear();
  state_.energy_ledger = {};
  state_.gas_enthalpy_start = state_.particle_enthalpy_start = 0.0;
  freeze_bodies();
  if (!gas_) {
    state_.gas = gas::GasField{};
  } else if (p_.start_state.gas) {
    if (Status s = check_gas_grid(*path); !s.ok()) return s;
  } else {
    gas_->allocate(state_);
  }
  char origin[160];
  std::snprintf(origin, sizeof origin, " at t = %.9g s (step %lld), checkpoint sha256 ",
                source_time, static_cast<long long>(source_step));
  const std::string source =
      (options_.start_state_source.empty() ? path->string() : options_.start_state_source) +
      origin + *digest;
  observer_.on_log("starting from " + source);
  io::RunInfo run_info{HOTBED_VERSION, options_.case_json, p_.seed, threads_, {}};
  run_info.start_state = source;
  auto writer = io::ResultsWriter::create(options_.output_dir, run_info);
  if (!writer.ok()) return writer.error();
  results_.emplace(std::move(*writer));
  if (Status s = emit_frame(); !s.ok()) return s;
  if (schedule_.snapshot_every > 0) return write_snapshot();
  return {};
}

Status Runner::emit_frame() {
  stats::FrameStats f = stats::compute_frame_stats(state_.particles, state_.pairs, state_.walls,
                                                   p_.output.agglomerate_size_bins);
  f.time = state_.time;
  f.step = state_.step;
  f.phase = phase();
  f.bed = bed_stats();
  f.merge_energy_loss = state_.merge_energy_loss;
  f.elutriated_spheres = static_cast<std::int64_t>(state_.elutriated.size());
  f.elutriated_mass = elutriated_mass(state_);
  if (gas_) f.gas_outlet_temperature = stats::gas_outlet_temperature(state_.gas);
  if (gas_)  // 0 until the first gas step has been made
    f.inlet_superficial_velocity =
        gas_flows() && state_.step > schedule_.settle_steps ? gas_->inlet_velocity() : 0.0;
  if (f.bed && gas_flows() && state_.step > schedule_.settle_steps) {
    stats::add_frame(state_.pressure_window, state_.time, f.bed->pressure_drop_ratio);
    f.defluidization = stats::defluidization(state_.particles, state_.gas.grid, *f.bed,
                                             stats::pressure_spread(state_.pressure_window));
    if (since_gas_on() >= stats::kAlarmGrace) watch_defluidization(*f.defluidization);
    stats::add_frame(state_.forecast_fit, since_gas_on(), f.defluidization->index);
    if (state_.alarm_armed) f.forecast = stats::forecast(state_.forecast_fit);
  }
  std::vector<double> cohesion;
  if (p_.bridges.enabled) {
    cohesion = stepper_.bridge_cohesion(state_);
    f.bridges = static_cast<std::int64_t>(cohesion.size());
    f.sintered_pairs = state_.sintered_pairs;
  }
  add_distributions(f, cohesion);
  add_profiles(f);
  if (Status s = flush_pressure_samples(); !s.ok()) return s;
  if (Status s = write_frame(f); !s.ok()) return s;
  ++state_.frames_written;
  last_frame_step_ = state_.step;

  Progress progress;
  progress.step = state_.step;
  progress.total_steps = schedule_.total_steps;
  progress.time = state_.time;
  progress.end_time = static_cast<double>(schedule_.total_steps) * stepper_.time_step();
  progress.wall_seconds = timer_.seconds();
  progress.steps_this_run = state_.step - start_step_;
  if (progress.wall_seconds > 0.0)
    progress.particle_steps_per_second = static_cast<double>(state_.step - start_step_) *
                                         static_cast<double>(state_.particles.size()) /
                                         progress.wall_seconds;
  observer_.on_frame(f, progress);
  return {};
}

void Runner::add_distributions(stats::FrameStats& f, const std::vector<double>& cohesion) {
  const int bins = p_.output.log_bins;
  const auto binned = [](const std::vector<double>& values, double lo, double hi, int n) {
    stats::Histogram h{stats::log_bin_edges(lo, hi, n), {}};
    h.counts = stats::log_histogram(values, h.edges);
    return h;
  };
  f.contact_time =
      binned(state_.ended_contact_times, stats::kContactTimeLow, stats::kContactTimeHigh, bins);
  f.agglomerate_mass =
      binned(state_.bodies.mass, stats::kAgglomerateMassLow, stats::kAgglomerateMassHigh, bins);
  if (p_.bridges.enabled) {
    f.cohesion_force = binned(cohesion, stats::kForceLow, stats::kForceHigh, bins);
    f.repulsion_force = binned(state_.judged_repulsion, stats::kForceLow, stats::kForceHigh, bins);
  }
  state_.ended_contact_times.clear();
  state_.judged_repulsion.clear();
}

void Runner::add_profiles(stats::FrameStats& f) const {
  if (!f.bed) return;
  const gas::GasGrid& g = state_.gas.grid;
  stats::VerticalProfiles profiles;
  profiles.z.resize(g.nz);
  for (int k = 0; k < g.nz; ++k) profiles.z[k] = g.cell_z(k);
  profiles.voidage = f.bed->voidage_profile;
  profiles.gas_temperature = stats::gas_temperature_profile(state_.gas);
  profiles.particle_temperature = stats::particle_temperature_profile(g, state_.particles);
  f.profiles = std::move(profiles);
}

Status Runner::write_frame(const stats::FrameStats& f) {
  if (Status s = results_->append_timeseries(timeseries_row(f)); !s.ok()) return s;
  if (!state_.elutriated.empty())
    if (Status s = results_->write_elutriated(state_.elutriated); !s.ok()) return s;
  if (f.profiles) {
    const stats::VerticalProfiles& v = *f.profiles;
    for (const auto& [name, values] :
         {std::pair{"voidage", &v.voidage}, std::pair{"gas_temperature", &v.gas_temperature},
          std::pair{"particle_temperature", &v.particle_temperature}})
      if (Status s = results_->append_profile(name, v.z, *values); !s.ok()) return s;
  }
  std::vector<std::pair<const char*, const stats::Histogram*>> distributions = {
      {"agglomerate_size", &f.agglomerate_size},
      {"contact_time", &f.contact_time},
      {"agglomerate_mass", &f.agglomerate_mass}};
  if (f.cohesion_force) distributions.emplace_back("cohesion_force", &*f.cohesion_force);
  if (f.repulsion_force) distributions.emplace_back("repulsion_force", &*f.repulsion_force);
  for (const auto& [name, h] : distributions)
    if (Status s = results_->append_distribution(name, h->edges, h->counts); !s.ok()) return s;
  return {};
}

std::vector<std::pair<std::string, double>> Runner::energy_accounting() const {
  const energy::EnergyLedger& ledger = gas_->ledger();
  // Heat the spheres took in the current CFD step, not yet handed to the gas.
  double pending = 0.0;
  for (double q : state_.particles.heat_sum) pending += q;
  return {{"enthalpy_in_j", ledger.inflow_j},
          {"enthalpy_out_j", ledger.outflow_j},
          {"heat_to_particles_j", ledger.to_particles_j + pending},
          {"heat_pending_j", pending},
          {"gas_enthalpy_change_j", gas_->gas_enthalpy(state_) - state_.gas_enthalpy_start},
          {"particle_enthalpy_change_j",
           gas_->particle_enthalpy(state_) - state_.particle_enthalpy_start}};
}

void Runner::watch_defluidization(const stats::Defluidization& d) {
  if (state_.alarm_armed && d.index >= stats::kAlarmThreshold) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "defluidization index %.2f at t = %.3f s: pressure drop off the bed weight %.2f, "
                  "no-bubbles %.2f, immobile %.0f %% and agglomerated %.0f %% of the bottom layer",
                  d.index, state_.time, d.support_loss, d.no_bubbles, 100.0 * d.immobile_bottom,
                  100.0 * d.agglomerated_bottom);
    observer_.on_alarm(Alarm{d.index, stats::kAlarmThreshold, state_.time, state_.step, text});
    state_.alarm_armed = false;
  } else if (!state_.alarm_armed && d.index < stats::kAlarmRearm) {
    state_.alarm_armed = true;
  }
}

std::optional<stats::BedStats> Runner::bed_stats() {
  if (!gas_) return std::nullopt;
  // While the gas is off the voidage is deposited for the statistics alone.
  if (!gas_flows()) gas_->deposit(state_);
  const double pressure_drop =
      gas_flows() ? gas_->pressure_drop(state_) : std::numeric_limits<double>::quiet_NaN();
  const double g = p_.gravity.enabled ? std::abs(p_.gravity.acceleration.z()) : 0.0;
  return stats::compute_bed_stats(state_.particles, state_.gas, pressure_drop, g);
}

Status Runner::advance() {
  if (gas_flows() && (state_.step - schedule_.settle_steps) % schedule_.cfd_every == 0) {
    if (Status s = gas_->gas_step(state_, state_.step == schedule_.settle_steps, since_gas_on());
        !s.ok())
      return s;
    const std::int64_t gas_steps = (state_.step - schedule_.settle_steps) / schedule_.cfd_every;
    if (schedule_.pressure_every > 0 && gas_steps % schedule_.pressure_every == 0) {
      // The field the step made is that of the step's end.
      pressure_times_.push_back(state_.time + p_.numerics.cfd_time_step);
      pressure_drops_.push_back(gas_->pressure_drop(state_));
    }
  }
  // Settling only prepares the packing: bridges grow from its end (or later, by the case).
  const bool bridging = state_.step >= schedule_.bridge_steps;
  return stepper_.step(state_, gas_flows() ? &*gas_ : nullptr, bridging);
}

Status Runner::write_snapshot() {
  // Snapshots list the spheres in id order, whatever order the engine keeps them in.
  const auto& p = state_.particles;
  const std::vector<std::int32_t> at = p.index_by_id();
  std::vector<Vec3> x(at.size()), v(at.size());
  std::vector<double> r(at.size()), t(at.size());
  std::vector<std::int32_t> body(at.size()), id(at.size());
  for (std::size_t k = 0; k < at.size(); ++k) {
    id[k] = p.id[at[k]];
    x[k] = p.position[at[k]];
    v[k] = p.velocity[at[k]];
    r[k] = p.radius[at[k]];
    t[k] = p.temperature[at[k]];
    body[k] = p.body[at[k]];
  }
  if (Status s = results_->write_snapshot(
          static_cast<int>(state_.snapshots_written), state_.time,
          io::SnapshotData{x, v, r, t, body, gas_ ? &state_.gas : nullptr, id});
      !s.ok())
    return s;
  ++state_.snapshots_written;
  observer_.on_snapshot(bed_picture(p, state_.time, p_.geometry.width, p_.geometry.height));
  return {};
}

Status Runner::flush_pressure_samples() {
  if (pressure_times_.empty()) return {};
  if (Status s = results_->append_pressure_samples(pressure_times_, pressure_drops_); !s.ok())
    return s;
  state_.pressure_samples_written += static_cast<std::int64_t>(pressure_times_.size());
  pressure_times_.clear();
  pressure_drops_.clear();
  return {};
}

Status Runner::checkpoint() {
  // The checkpoint counts the samples in results.h5: all that were taken.
  if (Status s = flush_pressure_samples(); !s.ok()) return s;
  if (gas_ && gas_->has_energy()) state_.energy_ledger = gas_->ledger();
  return write_checkpoint(options_.output_dir / kCheckpointName, state_,
                          CheckpointInfo{options_.case_json, threads_});
}

Status Runner::finish(RunStatus status) {
  // A completed run ends on a frame; a stopped one adds none off the schedule, so that the
  // run it resumes into writes exactly the frames of an uninterrupted run.
  if (status == RunStatus::kCompleted && last_frame_step_ != state_.step)
    if (Status s = emit_frame(); !s.ok()) return s;
  if (Status s = checkpoint(); !s.ok()) return s;
  io::RunSummary summary;
  summary.wall_seconds = timer_.seconds();
  summary.particle_steps =
      (state_.step - start_step_) * static_cast<std::int64_t>(state_.particles.size());
  // A run stopped before its end has not ended: it stays RUNNING (a job state, as the file's
  // status always is) until a restart from its checkpoint finishes it; the time says where.
  summary.status = status == RunStatus::kCompleted ? "SUCCEEDED" : "RUNNING";
  if (gas_ && gas_->has_energy()) summary.attributes = energy_accounting();
  if (status != RunStatus::kCompleted)
    summary.attributes.emplace_back("interrupted_at_s", state_.time);
  return results_->finish(summary);
}

Result<RunSummary> Runner::execute(std::stop_token stop) {
  const Status started = !options_.restart_from.empty() ? start_from_checkpoint()
                         : p_.start_state.enabled()     ? start_from_state()
                                                        : start_fresh();
  if (!started.ok()) return started.error();
  start_step_ = state_.step;
  timer_.reset();
  RunStatus status = RunStatus::kCompleted;
  while (state_.step < schedule_.total_steps) {
    if (stop.stop_requested()) {
      status = RunStatus::kStopped;
      break;
    }
    if (Status s = advance(); !s.ok()) return s.error();
    const std::int64_t step = state_.step;
    const bool frame = Schedule::due(step, schedule_.stats_every);
    const bool snapshot = Schedule::due(step, schedule_.snapshot_every);
    const bool checkpoint_due =
        Schedule::due(step, schedule_.checkpoint_every) && step < schedule_.total_steps;
    if (!frame && !snapshot && !checkpoint_due) continue;  // most steps: no clock read
    WallTimer output;
    if (frame)
      if (Status s = emit_frame(); !s.ok()) return s.error();
    if (snapshot)
      if (Status s = write_snapshot(); !s.ok()) return s.error();
    if (checkpoint_due)
      if (Status s = checkpoint(); !s.ok()) return s.error();
    output_seconds_ += output.seconds();
  }
  WallTimer output;
  if (Status s = finish(status); !s.ok()) return s.error();
  output_seconds_ += output.seconds();
  RunSummary summary;
  summary.status = status;
  summary.steps = state_.step;
  summary.time = state_.time;
  summary.wall_seconds = timer_.seconds();
  summary.particle_steps =
      (state_.step - start_step_) * static_cast<std::int64_t>(state_.particles.size());
  if (gas_) {
    summary.gas_seconds = gas_->gas_seconds();
    summary.coupling_seconds = gas_->coupling_seconds();
    summary.heat_seconds = gas_->heat_seconds();
  }
  summary.output_seconds = output_seconds_;
  return summary;
}

}  // namespace

Result<RunSummary> run(const params::CaseParams& p, const RunOptions& options, Observer& observer,
                       std::stop_token stop) {
  const params::ValidationReport report = validate_case(p);
  if (!report.errors.empty()) return Error{"the case is not valid", report.errors};
  for (const FieldError& w : report.warnings)
    observer.on_log("warning: " + w.field + ": " + w.message);
  const int threads = resolve_threads(options.threads);
#ifdef _OPENMP
  omp_set_num_threads(threads);
#endif
  Runner runner(p, options, observer, threads);
  return runner.execute(stop);
}

}  // namespace hotbed::sim
