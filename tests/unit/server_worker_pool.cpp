// WorkerPool: jobs claimed from the store run to SUCCEEDED with their results and numbered
// events; a watcher on the hub hears every event; cancel, a bad case and a drain stop end as
// DESIGN.md §5 says, and a drained job resumed by a new pool equals an uninterrupted run.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "hdf5_read.h"
#include "hotbed/core/vec3.h"
#include "hotbed/io/hdf5_file.h"
#include "hotbed/stats/frame_columns.h"
#include "hotbed/v1/service.pb.h"
#include "server/worker/job_events.h"
#include "server/worker/worker_pool.h"
#include "temp_store.h"

using namespace hotbed;
using test_support::read;
using namespace hotbed::server;
namespace fs = std::filesystem;

namespace {

constexpr const char* kOwner = "alice";

// `value` as JSON reads it back (std::to_string would print 5e-7 as 0.000000).
std::string exact(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// Two spheres colliding head on (cases/validation/two_sphere_collision.json), everything but
// contact switched off. `walls` keeps them in the box for long runs.
std::string sphere_case(double duration_s, double stats_interval_s, double checkpoint_interval_s,
                        bool walls, double dem_time_step_s = 5e-7) {
  const std::string wall = walls ? "true" : "false";
  return R"({
  "name": "two_spheres", "seed": 1,
  "particles": {
    "source": "PARTICLE_SOURCE_EXPLICIT",
    "explicit_particles": [
      { "position_m": { "x": 0.0044, "y": 0.001, "z": 0.005 },
        "velocity_m_per_s": { "x": 0.1, "y": 0, "z": 0 },
        "diameter_m": 1.0e-3, "temperature_k": 368.15 },
      { "position_m": { "x": 0.0056, "y": 0.001, "z": 0.005 },
        "velocity_m_per_s": { "x": -0.1, "y": 0, "z": 0 },
        "diameter_m": 1.0e-3, "temperature_k": 368.15 }
    ]
  },
  "geometry": { "width_m": 0.01, "thickness_m": 0.002, "height_m": 0.01,
    "walls": { "x_low": )" +
         wall + R"(, "x_high": )" + wall + R"(, "y_low": )" + wall + R"(, "y_high": )" + wall +
         R"(, "bottom": )" + wall + R"( } },
  "contact": { "normal_stiffness_n_per_m": 800, "restitution": 0.9, "friction": 0.3 },
  "gravity": { "enabled": false },
  "gas": { "enabled": false },
  "energy": { "enabled": false },
  "bridges": { "enabled": false },
  "numerics": { "dem_time_step_s": )" +
         exact(dem_time_step_s) + R"(, "cfd_time_step_s": 1e-4, "duration_s": )" +
         std::to_string(duration_s) + R"( },
  "settling": { "enabled": false },
  "output": { "stats_interval_s": )" +
         std::to_string(stats_interval_s) +
         R"(, "snapshot_interval_s": 0, "checkpoint_interval_s": )" +
         std::to_string(checkpoint_interval_s) + R"( }
})";
}

// 120 spheres at 130 °C, settled, then fluidized by gas at 130 °C with heat and bridges on: resting
// hot contacts grow necks within milliseconds and, judged continuously, sinter as they unload, so
// every distribution has counts. About a second.
std::string hot_bed_case() {
  return R"({
  "name": "hot_bed", "seed": 3,
  "particles": { "source": "PARTICLE_SOURCE_RANDOM", "species": [
    { "count": 60, "diameter_m": 0.001, "temperature_k": 403.15 },
    { "count": 60, "diameter_m": 0.0008, "temperature_k": 403.15 } ] },
  "geometry": { "width_m": 0.01, "thickness_m": 0.001, "height_m": 0.03 },
  "contact": { "normal_stiffness_n_per_m": 800, "restitution": 0.9, "friction": 0.3 },
  "gravity": { "enabled": true },
  "gas": { "enabled": true, "cells_x": 3, "cells_z": 9, "inlet_superficial_velocity_m_per_s": 1.05,
           "inlet_temperature_k": 403.15 },
  "energy": { "enabled": true },
  "bridges": { "enabled": true, "judgement": "BRIDGE_JUDGEMENT_CONTINUOUS" },
  "numerics": { "dem_time_step_s": 2e-6, "cfd_time_step_s": 1e-4, "duration_s": 0.1 },
  "settling": { "enabled": true, "duration_s": 0.03 },
  "output": { "stats_interval_s": 0.01, "snapshot_interval_s": 0, "checkpoint_interval_s": 0 }
})";
}

// 6000 steps, 31 frames: well under a second.
std::string short_case() { return sphere_case(0.003, 1e-4, 0, false); }
// Long enough to be stopped while it runs.
std::string long_case() { return sphere_case(0.25, 0.01, 0.05, true); }

struct Decoded {
  std::vector<std::int64_t> seqs;
  std::vector<v1::JobEvent> events;
  std::vector<std::string> kinds;
};

// Polls `done` every 5 ms until it holds or `timeout` passes; returns whether it held.
bool eventually(const std::function<bool()>& done,
                std::chrono::milliseconds timeout = std::chrono::seconds(60)) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

// What a watcher hears of one job.
struct Watcher {
  std::mutex mutex;
  std::vector<std::int64_t> seqs;
  bool closed = false;
  void operator()(std::int64_t seq, bool is_closed) {
    std::lock_guard lock(mutex);
    if (is_closed) {
      closed = true;
      return;
    }
    seqs.push_back(seq);
  }
};

std::vector<v1::JobState> state_path(const Decoded& d) {
  std::vector<v1::JobState> path;
  for (const auto& e : d.events)
    if (e.has_state_change()) path.push_back(e.state_change().to_state());
  return path;
}

class WorkerPoolTest : public ::testing::Test {
 protected:
  std::unique_ptr<WorkerPool> make_pool(int max_concurrent = 1) {
    WorkerOptions o;
    o.total_threads = max_concurrent;  // one engine thread per job: repeatable results
    o.max_concurrent = max_concurrent;
    o.poll_interval = std::chrono::milliseconds(20);
    return std::make_unique<WorkerPool>(*store_, hub_, cancels_, o);
  }

  std::string submit(const std::string& case_json) {
    auto r = store_->submit(SubmitSpec{"", kOwner, "job", {}, case_json, {}});
    EXPECT_TRUE(r.ok()) << r.error().to_string();
    return r.ok() ? r->id : std::string();
  }

  JobRecord get(const std::string& id) {
    auto r = store_->get(kOwner, id);
    EXPECT_TRUE(r.ok()) << r.error().to_string();
    return r.ok() ? *r : JobRecord{};
  }

  bool wait_state(const std::string& id, JobState state) {
    return eventually([&] { return get(id).state == state; });
  }

  /// Waits for a terminal `state` and its last event: the store's state changes first, then the
  /// StateChange event is stored and the job's stream closed.
  bool wait_end(const std::string& id, JobState state) {
    return wait_state(id, state) && eventually([&] { return hub_.closed(id); });
  }

  Decoded events(const std::string& id) {
    Decoded d;
    auto all = store_->events(id, 1, 100000);
    EXPECT_TRUE(all.ok());
    if (!all.ok()) return d;
    for (const JobEvent& e : *all) {
      v1::JobEvent event;
      EXPECT_TRUE(event.ParseFromString(e.payload)) << e.seq;
      d.seqs.push_back(e.seq);
      d.kinds.push_back(e.kind);
      d.events.push_back(event);
    }
    return d;
  }

  fs::path job_dir(const std::string& id) { return *store_->job_dir(id); }

  test_support::TempStore store_{"hotbed-worker"};
  StreamHub hub_;
  CancelRegistry cancels_;
};

void expect_numbered_without_gaps(const Decoded& d) {
  for (std::size_t i = 0; i < d.seqs.size(); ++i) ASSERT_EQ(d.seqs[i], std::int64_t(i) + 1);
}

std::vector<std::int64_t> frame_steps(const Decoded& d) {
  std::vector<std::int64_t> steps;
  for (const auto& e : d.events)
    if (e.has_stats_frame()) steps.push_back(e.stats_frame().step());
  return steps;
}

}  // namespace

TEST_F(WorkerPoolTest, ASubmittedJobRunsToSucceededWithItsEvents) {
  const std::string id = submit(short_case());
  Watcher watcher;
  hub_.subscribe(id, std::ref(watcher));
  auto pool = make_pool();
  EXPECT_EQ(pool->workers(), 1);
  EXPECT_EQ(pool->threads_per_job(), 1);
  EXPECT_EQ(pool->particle_steps_per_second(), 0.0);
  pool->start();
  pool->notify();
  ASSERT_TRUE(wait_end(id, JobState::kSucceeded)) << get(id).error;

  const JobRecord job = get(id);
  EXPECT_EQ(job.progress.step, 6000);
  EXPECT_EQ(job.progress.total_steps, 6000);
  EXPECT_NEAR(job.progress.simulated_time_s, 0.003, 1e-12);
  const fs::path dir = job_dir(id);
  for (const char* name : {"results.h5", "checkpoint.h5", "case.json", "log.txt"})
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  std::ifstream log(dir / "log.txt");
  const std::string log_text((std::istreambuf_iterator<char>(log)), {});
  EXPECT_NE(log_text.find("INFO state SUCCEEDED: finished at t = 0.003 s"), std::string::npos)
      << log_text;
  EXPECT_GT(pool->particle_steps_per_second(), 0.0);
  EXPECT_EQ(pool->busy(), 0);

  const Decoded d = events(id);
  expect_numbered_without_gaps(d);
  ASSERT_GE(d.events.size(), 3u);
  EXPECT_EQ(state_path(d),
            (std::vector<v1::JobState>{v1::JOB_STATE_RUNNING, v1::JOB_STATE_SUCCEEDED}));
  EXPECT_TRUE(d.events.front().has_state_change());
  EXPECT_EQ(d.events.front().state_change().from_state(), v1::JOB_STATE_QUEUED);
  EXPECT_TRUE(d.events.back().has_state_change());
  EXPECT_EQ(d.events.back().state_change().from_state(), v1::JOB_STATE_RUNNING);
  EXPECT_GT(d.events.back().time().seconds(), 0);

  // Every frame of results.h5 is an event, in order, with the same values.
  const auto time = read<double>(dir / "results.h5", "/timeseries/time");
  const auto energy = read<double>(dir / "results.h5", "/timeseries/kinetic_energy");
  std::vector<double> event_time, event_energy;
  for (std::size_t i = 0; i < d.events.size(); ++i) {
    if (!d.events[i].has_stats_frame()) continue;
    EXPECT_EQ(d.kinds[i], kFrameEventKind);
    const v1::StatsFrame& f = d.events[i].stats_frame();
    event_time.push_back(f.time_s());
    event_energy.push_back(f.kinetic_energy_j());
    EXPECT_EQ(f.phase(), v1::RUN_PHASE_MAIN);
    EXPECT_FALSE(f.has_gas_outlet_temperature_k());
    EXPECT_FALSE(f.has_bridges());
    EXPECT_EQ(f.largest_agglomerate(), 1);
    EXPECT_EQ(f.agglomerate_size().bin_edges_size(), f.agglomerate_size().counts_size() + 1);
    EXPECT_EQ(f.agglomerate_size().counts(0), 2);  // two free spheres
    EXPECT_EQ(f.progress().total_steps(), 6000);
  }
  EXPECT_EQ(time.size(), 31u);
  EXPECT_EQ(event_time, time);
  EXPECT_EQ(event_energy, energy);
  EXPECT_EQ(frame_steps(d).back(), 6000);

  // The watcher was told of each seq, in order, then of the close.
  std::lock_guard lock(watcher.mutex);
  std::vector<std::int64_t> expected(d.seqs.begin(), d.seqs.end());
  EXPECT_EQ(watcher.seqs, expected);
  EXPECT_TRUE(watcher.closed);
}

// The stream carries the statistics of PHYSICS.md §7 that results.h5 holds: each frame's
// distributions and vertical profiles are the file's rows, value for value.
TEST_F(WorkerPoolTest, StreamedFramesCarryTheDistributionsAndProfilesOfTheResults) {
  const std::string id = submit(hot_bed_case());
  auto pool = make_pool();
  pool->start();
  pool->notify();
  ASSERT_TRUE(wait_end(id, JobState::kSucceeded)) << get(id).error;
  const fs::path results = job_dir(id) / "results.h5";

  std::vector<v1::StatsFrame> frames;
  for (const auto& e : events(id).events)
    if (e.has_stats_frame()) frames.push_back(e.stats_frame());
  ASSERT_EQ(frames.size(), 14u);  // t = 0, 0.01, …, 0.13 s

  using Pick = const v1::Histogram& (v1::StatsFrame::*)() const;
  for (const auto& [name, pick] :
       {std::pair<std::string, Pick>{"agglomerate_mass", &v1::StatsFrame::agglomerate_mass},
        std::pair<std::string, Pick>{"contact_time", &v1::StatsFrame::contact_time},
        std::pair<std::string, Pick>{"cohesion_force", &v1::StatsFrame::cohesion_force},
        std::pair<std::string, Pick>{"repulsion_force", &v1::StatsFrame::repulsion_force}}) {
    SCOPED_TRACE(name);
    const auto edges = read<double>(results, "/distributions/" + name + "/bin_edges");
    const auto counts = read<std::int64_t>(results, "/distributions/" + name + "/counts");
    const std::size_t bins = edges.size() - 1;
    ASSERT_EQ(counts.size(), frames.size() * bins);
    std::int64_t total = 0;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const v1::Histogram& h = (frames[k].*pick)();
      ASSERT_EQ(std::vector<double>(h.bin_edges().begin(), h.bin_edges().end()), edges);
      const std::vector<std::int64_t> row(counts.begin() + k * bins,
                                          counts.begin() + (k + 1) * bins);
      EXPECT_EQ(std::vector<std::int64_t>(h.counts().begin(), h.counts().end()), row)
          << "frame " << k;
      for (auto c : row) total += c;
    }
    EXPECT_GT(total, 0) << "the hot bed fills every distribution";
  }

  const auto z = read<double>(results, "/profiles/z");
  ASSERT_EQ(z.size(), 9u);
  using Column = const google::protobuf::RepeatedField<double>& (v1::VerticalProfiles::*)() const;
  for (const auto& [name, pick] :
       {std::pair<std::string, Column>{"voidage", &v1::VerticalProfiles::voidage},
        std::pair<std::string, Column>{"gas_temperature", &v1::VerticalProfiles::gas_temperature_k},
        std::pair<std::string, Column>{"particle_temperature",
                                       &v1::VerticalProfiles::particle_temperature_k}}) {
    SCOPED_TRACE(name);
    const auto rows = read<double>(results, "/profiles/" + name);
    ASSERT_EQ(rows.size(), frames.size() * z.size());
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const v1::VerticalProfiles& v = frames[k].profiles();
      ASSERT_EQ(std::vector<double>(v.z_m().begin(), v.z_m().end()), z);
      const auto& column = (v.*pick)();
      ASSERT_EQ(column.size(), static_cast<int>(z.size()));
      for (std::size_t r = 0; r < z.size(); ++r) {
        const double file = rows[k * z.size() + r];
        if (std::isnan(file))
          EXPECT_TRUE(std::isnan(column[r])) << "frame " << k << ", row " << r;
        else
          EXPECT_EQ(column[r], file) << "frame " << k << ", row " << r;
      }
    }
  }
  // The hot gas enters the bottom row at the inlet temperature.
  EXPECT_NEAR(frames.back().profiles().gas_temperature_k(0), 403.15, 1.0);

  // Every scalar column of /timeseries/ reaches the stream with the file's values, frame by
  // frame (sintered_pairs and merge_energy_loss once did not).
  auto file = io::Hdf5File::open(results);
  ASSERT_TRUE(file.ok());
  const auto names = file->children("/timeseries");
  ASSERT_TRUE(names.ok());
  for (const stats::FrameColumn& column : stats::frame_columns()) {
    if (column.stream_field.empty()) continue;
    SCOPED_TRACE(std::string(column.name));
    ASSERT_NE(std::find(names->begin(), names->end(), column.name), names->end())
        << "the hot bed has every column";
    const auto* field =
        v1::StatsFrame::descriptor()->FindFieldByName(std::string(column.stream_field));
    ASSERT_TRUE(field);
    const auto* reflection = frames[0].GetReflection();
    const std::string dataset = "/timeseries/" + std::string(column.name);
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const bool has = !field->has_presence() || reflection->HasField(frames[k], field);
      if (column.integer) {
        const auto values = read<std::int64_t>(results, dataset);
        ASSERT_TRUE(has) << "frame " << k;
        EXPECT_EQ(reflection->GetInt64(frames[k], field), values[k]) << "frame " << k;
      } else {
        const auto values = read<double>(results, dataset);
        if (std::isnan(values[k])) {
          EXPECT_FALSE(has) << "frame " << k << ": no value yet is left unset";
        } else {
          ASSERT_TRUE(has) << "frame " << k;
          EXPECT_EQ(reflection->GetDouble(frames[k], field), values[k]) << "frame " << k;
        }
      }
    }
  }
}

TEST_F(WorkerPoolTest, SeveralJobsRunSideBySide) {
  auto pool = make_pool(2);
  EXPECT_EQ(pool->workers(), 2);
  pool->start();
  std::vector<std::string> ids;
  for (int i = 0; i < 3; ++i) {
    ids.push_back(submit(short_case()));
    pool->notify();
  }
  for (const auto& id : ids) {
    ASSERT_TRUE(wait_end(id, JobState::kSucceeded)) << get(id).error;
    expect_numbered_without_gaps(events(id));
  }
  // Same case, same thread count: identical results.
  EXPECT_EQ(read<double>(job_dir(ids[0]) / "results.h5", "/timeseries/kinetic_energy"),
            read<double>(job_dir(ids[2]) / "results.h5", "/timeseries/kinetic_energy"));
}

TEST_F(WorkerPoolTest, CancelOfARunningJobEndsCancelled) {
  const std::string id = submit(long_case());
  auto pool = make_pool();
  pool->start();
  ASSERT_TRUE(eventually([&] { return hub_.latest(id) >= 3; }));  // running, frames coming
  ASSERT_TRUE(store_->cancel(kOwner, id, "cancelled by the test").ok());
  EXPECT_TRUE(cancels_.request_stop(id));
  ASSERT_TRUE(wait_end(id, JobState::kCancelled));
  EXPECT_FALSE(cancels_.contains(id));
  const JobRecord job = get(id);
  EXPECT_LT(job.progress.step, job.progress.total_steps);
  const Decoded d = events(id);
  expect_numbered_without_gaps(d);
  ASSERT_TRUE(d.events.back().has_state_change());
  EXPECT_EQ(d.events.back().state_change().to_state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(d.events.back().state_change().message(), "cancelled by the test");
  EXPECT_TRUE(fs::exists(job_dir(id) / "checkpoint.h5"));
}

TEST_F(WorkerPoolTest, APlainStopLetsTheRunningJobFinishAndClaimsNoMore) {
  const std::string running = submit(long_case());
  const std::string waiting = submit(short_case());
  auto pool = make_pool();
  pool->start();
  ASSERT_TRUE(eventually([&] { return hub_.latest(running) >= 3; }));
  pool->stop(/*drain=*/false);
  EXPECT_EQ(get(running).state, JobState::kSucceeded);
  EXPECT_TRUE(hub_.closed(running));
  EXPECT_EQ(get(waiting).state, JobState::kQueued);
  EXPECT_EQ(pool->busy(), 0);
  pool->start();  // a pool starts again after a stop
  ASSERT_TRUE(wait_end(waiting, JobState::kSucceeded)) << get(waiting).error;
}

TEST_F(WorkerPoolTest, ACaseTheEngineRefusesFailsWithTheFieldNamed) {
  // A DEM step beyond the stability limit 2/ω0: the engine's validation refuses it.
  const std::string gas = submit(sphere_case(0.001, 1e-4, 0, false, /*dem_time_step_s=*/1e-4));
  const std::string typo = submit(R"({"name": "x", "numerics": {"duration_ss": 1}})");
  auto pool = make_pool();
  pool->start();
  ASSERT_TRUE(wait_end(gas, JobState::kFailed));
  ASSERT_TRUE(wait_end(typo, JobState::kFailed));
  EXPECT_NE(get(gas).error.find("numerics.dem_time_step_s"), std::string::npos) << get(gas).error;
  EXPECT_NE(get(typo).error.find("duration_ss"), std::string::npos) << get(typo).error;
  for (const auto& id : {gas, typo}) {
    const Decoded d = events(id);
    expect_numbered_without_gaps(d);
    EXPECT_EQ(state_path(d),
              (std::vector<v1::JobState>{v1::JOB_STATE_RUNNING, v1::JOB_STATE_FAILED}));
    EXPECT_EQ(d.events.back().state_change().message(), get(id).error);
    EXPECT_TRUE(hub_.closed(id));
    EXPECT_TRUE(fs::exists(job_dir(id) / "case.json"));
  }
}

TEST_F(WorkerPoolTest, ADrainedJobResumesAndEqualsAnUninterruptedRun) {
  const std::string id = submit(long_case());
  {
    auto pool = make_pool();
    pool->start();
    ASSERT_TRUE(eventually([&] { return hub_.latest(id) >= 8; }));
    pool->stop(/*drain=*/true);
    EXPECT_FALSE(pool->running());
  }
  JobRecord stopped = get(id);
  ASSERT_EQ(stopped.state, JobState::kRunning) << "finished before the stop; lengthen the case";
  EXPECT_TRUE(fs::exists(job_dir(id) / "checkpoint.h5"));
  EXPECT_FALSE(hub_.closed(id));
  const std::int64_t stopped_at = stopped.progress.step;
  EXPECT_LT(stopped_at, stopped.progress.total_steps);

  // A restart: a new store handle, crash recovery, a new pool, and a reference job.
  store_.reopen();
  auto requeued = store_->requeue_running();
  ASSERT_TRUE(requeued.ok());
  ASSERT_EQ(requeued->size(), 1u);
  EXPECT_EQ((*requeued)[0].id, id);
  const std::string reference = submit(long_case());
  auto pool = make_pool();
  pool->start();
  ASSERT_TRUE(wait_end(id, JobState::kSucceeded)) << get(id).error;
  ASSERT_TRUE(wait_end(reference, JobState::kSucceeded)) << get(reference).error;
  EXPECT_EQ(get(id).attempts, 2);

  const Decoded d = events(id);
  expect_numbered_without_gaps(d);
  EXPECT_EQ(state_path(d),
            (std::vector<v1::JobState>{v1::JOB_STATE_RUNNING, v1::JOB_STATE_QUEUED,
                                       v1::JOB_STATE_RUNNING, v1::JOB_STATE_SUCCEEDED}));
  std::vector<std::string> messages;
  for (const auto& e : d.events)
    if (e.has_state_change()) messages.push_back(e.state_change().message());
  EXPECT_EQ(messages[2], "resumed from its checkpoint (attempt 2)");
  const auto steps = frame_steps(d);
  for (std::size_t i = 1; i < steps.size(); ++i) EXPECT_LT(steps[i - 1], steps[i]) << i;

  // The resumed results hold every frame of the uninterrupted run with the same values, plus
  // at most the frame sim::run adds where it was stopped.
  const fs::path a = job_dir(reference) / "results.h5", b = job_dir(id) / "results.h5";
  const auto time_a = read<double>(a, "/timeseries/time");
  const auto time_b = read<double>(b, "/timeseries/time");
  const auto energy_a = read<double>(a, "/timeseries/kinetic_energy");
  const auto energy_b = read<double>(b, "/timeseries/kinetic_energy");
  ASSERT_EQ(time_b.size(), energy_b.size());
  const std::set<double> times(time_a.begin(), time_a.end());
  std::vector<double> common;
  for (std::size_t i = 0; i < time_b.size(); ++i)
    if (times.count(time_b[i])) common.push_back(energy_b[i]);
  EXPECT_EQ(common, energy_a);
  EXPECT_LE(time_b.size() - time_a.size(), 1u);
  EXPECT_EQ(read<Vec3>(job_dir(reference) / "checkpoint.h5", "/particles/position"),
            read<Vec3>(job_dir(id) / "checkpoint.h5", "/particles/position"));
  EXPECT_EQ(steps.size(), time_b.size()) << "each frame stored once";
}
