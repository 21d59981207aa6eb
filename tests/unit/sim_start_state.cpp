// Starting a case from an earlier run's state (params.start_state, the settle-once sweep): the
// new run begins at t = 0 on exactly the stored particles, bodies and contact history, takes
// the gas only when asked, records where its state came from, and is refused on another bed.
// Also the translation-only switch (agglomerates.frozen_rotation) in a hot bed.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "hdf5_read.h"
#include "hotbed/io/hdf5_file.h"
#include "hotbed/sim/checkpoint.h"
#include "hotbed/sim/run.h"

using namespace hotbed;
using test_support::read;
namespace fs = std::filesystem;

namespace {

class Quiet : public sim::Observer {};

// A narrow hot bed with gas, heat and bridges: 200 spheres on 4 × 12 cells.
params::CaseParams small_bed() {
  params::CaseParams p;
  p.geometry.width = 0.01;
  p.geometry.height = 0.04;
  p.insertion.species = {{100, 1.0e-3, 0, 368.15}, {100, 0.8e-3, 0, 368.15}};
  p.gas.cells_x = 4;
  p.gas.cells_z = 12;
  p.gas.inlet_temperature = 403.15;
  p.numerics.dem_time_step = 2e-6;
  p.settling.duration = 0.04;
  p.numerics.duration = 0.01;
  p.output.stats_interval = 0.002;
  p.output.snapshot_interval = 0.01;
  p.output.checkpoint_interval = 0.0;
  return p;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("hotbed_start_state_" + name);
  fs::remove_all(dir);
  return dir;
}

Result<sim::RunSummary> run_case(const params::CaseParams& p, const fs::path& dir) {
  Quiet quiet;
  sim::RunOptions o;
  o.output_dir = dir;
  o.threads = 1;
  o.case_json = "{}";
  return sim::run(p, o, quiet);
}

std::string root_text(const fs::path& file, const std::string& name) {
  auto f = io::Hdf5File::open(file);
  auto value = f->read_attribute<std::string>("/", name);
  return value.ok() ? *value : std::string();
}

// The settled bed, once for every test here.
const fs::path& settled() {
  static const fs::path dir = [] {
    const fs::path d = fresh_dir("settled");
    params::CaseParams p = small_bed();
    p.numerics.duration = 0.0;  // settling only
    auto r = run_case(p, d);
    EXPECT_TRUE(r.ok()) << r.error().to_string();
    return d;
  }();
  return dir;
}

params::CaseParams from_settled() {
  params::CaseParams p = small_bed();
  p.settling.enabled = false;
  p.start_state.checkpoint_path = (settled() / "checkpoint.h5").string();
  return p;
}

}  // namespace

TEST(StartState, BeginsAtTimeZeroOnTheStoredParticlesAndRecordsItsSource) {
  const fs::path dir = fresh_dir("fan");
  auto r = run_case(from_settled(), dir);
  ASSERT_TRUE(r.ok()) << r.error().to_string();
  EXPECT_NEAR(r->time, 0.01, 1e-12);
  const fs::path results = dir / "results.h5";
  const auto time = read<double>(results, "/timeseries/time");
  ASSERT_FALSE(time.empty());
  EXPECT_EQ(time.front(), 0.0);
  // The first snapshot (t = 0) is the settled bed as the checkpoint holds it, sphere by sphere
  // in id order; the settled run's own last snapshot is the same state.
  EXPECT_EQ(read<Vec3>(results, "/snapshots/000000/position"),
            read<Vec3>(settled() / "results.h5", "/snapshots/000004/position"));
  const std::string source = root_text(results, "start_state");
  EXPECT_NE(source.find("checkpoint.h5 at t = 0.04 s (step 20000), checkpoint sha256 "),
            std::string::npos)
      << source;
  // The gas started afresh: it flows from this run's gas-on, not the settled run's.
  EXPECT_EQ(read<std::int64_t>(results, "/timeseries/phase").front(), 1);
}

TEST(StartState, EqualsAnotherRunFromTheSameCheckpointAndDiffersWithItsOwnGas) {
  const fs::path a = fresh_dir("a"), b = fresh_dir("b"), cold = fresh_dir("cold");
  ASSERT_TRUE(run_case(from_settled(), a).ok());
  ASSERT_TRUE(run_case(from_settled(), b).ok());
  for (const char* column : {"/timeseries/mean_particle_temperature", "/timeseries/pressure_drop",
                             "/timeseries/kinetic_energy"})
    EXPECT_EQ(read<double>(a / "results.h5", column), read<double>(b / "results.h5", column))
        << column;
  EXPECT_EQ(read<std::int64_t>(a / "results.h5", "/timeseries/contacts"),
            read<std::int64_t>(b / "results.h5", "/timeseries/contacts"));
  params::CaseParams colder = from_settled();
  colder.gas.inlet_temperature = 383.15;
  ASSERT_TRUE(run_case(colder, cold).ok());
  const auto hot_t = read<double>(a / "results.h5", "/timeseries/mean_particle_temperature");
  const auto cold_t = read<double>(cold / "results.h5", "/timeseries/mean_particle_temperature");
  EXPECT_EQ(hot_t.front(), cold_t.front());  // the same bed at the start
  EXPECT_GT(hot_t.back(), cold_t.back());    // its own inlet temperature since
}

TEST(StartState, TakesTheGasFieldOnlyWhenAsked) {
  // A state with flowing gas: the settled bed after 0.01 s of gas.
  const fs::path flowing = fresh_dir("flowing"), with_gas = fresh_dir("with_gas"),
                 fresh_gas = fresh_dir("fresh_gas");
  ASSERT_TRUE(run_case(from_settled(), flowing).ok());
  params::CaseParams p = from_settled();
  p.start_state.checkpoint_path = (flowing / "checkpoint.h5").string();
  p.numerics.duration = 0.002;
  ASSERT_TRUE(run_case(p, fresh_gas).ok());
  p.start_state.gas = true;
  ASSERT_TRUE(run_case(p, with_gas).ok());
  // The first frame's gas temperature in the bottom row of cells (the first 4 values).
  const double taken = read<double>(with_gas / "results.h5", "/profiles/gas_temperature")[0];
  const double fresh = read<double>(fresh_gas / "results.h5", "/profiles/gas_temperature")[0];
  EXPECT_NEAR(fresh, 368.15, 1e-9);  // gas.initial_temperature_k
  EXPECT_GT(taken, fresh + 1.0);     // the hot gas of the earlier run
}

TEST(StartState, IsRefusedOnAnotherBedByTheEngine) {
  // The engine refuses a count that does not match the file.
  params::CaseParams fewer = from_settled();
  fewer.insertion.species[0].count = 90;
  auto r = run_case(fewer, fresh_dir("fewer"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("holds 200 spheres, the case describes 190"), std::string::npos)
      << r.error().message;
  // And a missing file names the field.
  params::CaseParams missing = from_settled();
  missing.start_state.checkpoint_path = "/nonexistent/checkpoint.h5";
  r = run_case(missing, fresh_dir("missing"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().to_string().find("start_state"), std::string::npos);
  // A job id means a server's job: a local run cannot resolve it.
  params::CaseParams job = from_settled();
  job.start_state.checkpoint_path.clear();
  job.start_state.job_id = "j-0123456789abcdef";
  r = run_case(job, fresh_dir("job"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("start_state.job_id"), std::string::npos);
}

TEST(FrozenRotation, RunsAHotBedWithoutTurningAnyAgglomerate) {
  const fs::path dir = fresh_dir("frozen");
  params::CaseParams p = from_settled();
  p.agglomerates.frozen_rotation = true;
  p.numerics.duration = 0.02;
  auto r = run_case(p, dir);
  ASSERT_TRUE(r.ok()) << r.error().to_string();
  const auto momentum = read<Vec3>(dir / "checkpoint.h5", "/bodies/angular_momentum");
  for (const Vec3& l : momentum) EXPECT_EQ(l, Vec3::Zero());
}
