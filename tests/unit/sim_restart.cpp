// A run restarted from its checkpoint equals the uninterrupted run bit for bit (DESIGN.md §3):
// every particle field, the rigid bodies and the whole results timeseries. Also: the same case
// and seed twice give identical results, and a bad case is refused before anything runs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "hdf5_read.h"
#include "hotbed/io/hdf5_file.h"
#include "hotbed/sim/run.h"
#include "run_in_fresh_dir.h"

using namespace hotbed;
using test_support::read;
namespace fs = std::filesystem;

namespace {

params::CaseParams small_case(double duration) {
  params::CaseParams p;
  p.gas.enabled = p.energy.enabled = p.bridges.enabled = false;
  p.settling.enabled = false;
  p.geometry.width = 0.01;
  p.geometry.height = 0.06;
  p.insertion.species = {{150, 1.0e-3, 0, 368.15}, {150, 0.8e-3, 0, 368.15}};
  p.agglomerates.glue_groups = {{0, 1, 2}};  // a rigid body from the start
  p.numerics.duration = duration;
  p.output.stats_interval = 0.0005;
  p.output.snapshot_interval = 0.0025;
  p.output.checkpoint_interval = 0.0025;
  return p;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("hotbed_restart_" + name);
  fs::remove_all(dir);
  return dir;
}

Result<sim::RunSummary> run_case(const params::CaseParams& p, const fs::path& dir,
                                 const fs::path& restart = {}) {
  return test_support::run_in_dir(p, dir, 2, restart);
}

void expect_same_state(const fs::path& a, const fs::path& b) {
  for (const char* field : {"position", "velocity", "angular_velocity", "force", "torque"})
    EXPECT_EQ(read<Vec3>(a, std::string("/particles/") + field),
              read<Vec3>(b, std::string("/particles/") + field))
        << field;
  EXPECT_EQ(read<std::int32_t>(a, "/particles/id"), read<std::int32_t>(b, "/particles/id"));
  EXPECT_EQ(read<Vec3>(a, "/bodies/angular_momentum"), read<Vec3>(b, "/bodies/angular_momentum"));
  EXPECT_EQ(read<double>(a, "/bodies/orientation"), read<double>(b, "/bodies/orientation"));
  EXPECT_EQ(read<Vec3>(a, "/pairs/shear"), read<Vec3>(b, "/pairs/shear"));
}

}  // namespace

TEST(Restart, EqualsTheUninterruptedRunBitForBit) {
  const fs::path whole = fresh_dir("whole"), split = fresh_dir("split");
  auto first = run_case(small_case(0.01), whole);
  ASSERT_TRUE(first.ok()) << first.error().to_string();
  ASSERT_TRUE(run_case(small_case(0.005), split).ok());
  auto resumed = run_case(small_case(0.01), split, split / "checkpoint.h5");
  ASSERT_TRUE(resumed.ok()) << resumed.error().to_string();
  EXPECT_EQ(resumed->steps, 20000);

  expect_same_state(whole / "checkpoint.h5", split / "checkpoint.h5");
  const fs::path ra = whole / "results.h5", rb = split / "results.h5";
  const auto time = read<double>(ra, "/timeseries/time");
  EXPECT_EQ(time.size(), 21u);
  EXPECT_EQ(time, read<double>(rb, "/timeseries/time"));
  EXPECT_EQ(read<double>(ra, "/timeseries/kinetic_energy"),
            read<double>(rb, "/timeseries/kinetic_energy"));
  EXPECT_EQ(read<std::int64_t>(ra, "/timeseries/contacts"),
            read<std::int64_t>(rb, "/timeseries/contacts"));
  EXPECT_EQ(read<Vec3>(ra, "/snapshots/000004/position"),
            read<Vec3>(rb, "/snapshots/000004/position"));
  // The bodies' members really moved as one: three members stayed glued.
  const auto body = read<std::int32_t>(rb, "/snapshots/000004/body");
  EXPECT_EQ(body[0], 0);
  EXPECT_EQ(body[1], 0);
  EXPECT_EQ(body[2], 0);
  EXPECT_EQ(body[3], -1);
}

// The small bed fluidized: settling ends after 2000 steps, then a CFD step every 200 DEM
// steps; a frame every 900 steps. The split run stops on a frame but mid CFD step (step 9900),
// so the resumed run must carry on with the frozen drag and the gas field of the checkpoint.
params::CaseParams small_gas_case(double duration) {
  params::CaseParams p = small_case(duration);
  p.gas.enabled = true;
  p.gas.cells_x = 4;
  p.gas.cells_z = 20;
  p.gas.inlet_superficial_velocity = 0.6;
  p.settling.enabled = true;
  p.settling.duration = 0.001;
  p.output.stats_interval = 0.00045;
  p.output.pressure_sample_interval = 0.0002;  // every second CFD step
  return p;
}

TEST(Restart, WithGasEqualsTheUninterruptedRunBitForBit) {
  const fs::path whole = fresh_dir("gas_whole"), split = fresh_dir("gas_split");
  ASSERT_TRUE(run_case(small_gas_case(0.008), whole).ok());
  ASSERT_TRUE(run_case(small_gas_case(0.00395), split).ok());
  auto resumed = run_case(small_gas_case(0.008), split, split / "checkpoint.h5");
  ASSERT_TRUE(resumed.ok()) << resumed.error().to_string();

  expect_same_state(whole / "checkpoint.h5", split / "checkpoint.h5");
  for (const char* field :
       {"/gas/u", "/gas/w", "/gas/pressure", "/gas/voidage", "/particles/drag_coefficient"})
    EXPECT_EQ(read<double>(whole / "checkpoint.h5", field),
              read<double>(split / "checkpoint.h5", field))
        << field;
  const fs::path ra = whole / "results.h5", rb = split / "results.h5";
  const auto dp = read<double>(ra, "/timeseries/pressure_drop");
  EXPECT_EQ(read<double>(ra, "/timeseries/time").size(), 21u);
  EXPECT_GT(dp.back(), 0.0) << "the gas flows through the bed";
  for (const char* column : {"/timeseries/pressure_drop", "/timeseries/bed_height",
                             "/timeseries/bubble_fraction", "/timeseries/kinetic_energy"}) {
    const auto a = read<double>(ra, column), b = read<double>(rb, column);
    ASSERT_EQ(a.size(), b.size()) << column;
    for (std::size_t k = 0; k < a.size(); ++k)  // NaN (no gas yet) equals NaN here
      EXPECT_TRUE(a[k] == b[k] || (std::isnan(a[k]) && std::isnan(b[k]))) << column << " " << k;
  }
  EXPECT_EQ(read<double>(ra, "/profiles/voidage"), read<double>(rb, "/profiles/voidage"));
  // 80 CFD steps, every second one sampled, none twice and none lost across the restart.
  const auto samples = read<double>(ra, "/pressure_signal/time");
  EXPECT_EQ(samples.size(), 40u);
  EXPECT_EQ(samples, read<double>(rb, "/pressure_signal/time"));
  EXPECT_EQ(read<double>(ra, "/pressure_signal/pressure_drop"),
            read<double>(rb, "/pressure_signal/pressure_drop"));
}

// The same on a grid two cells thick (6 mm, conjugate gradients for the pressure from φ = 0
// every step, so a restart cannot start the solve elsewhere): the checkpoint carries v too.
TEST(Restart, OnAGridMoreThanOneCellThickEqualsTheUninterruptedRunBitForBit) {
  const auto thick = [](double duration) {
    params::CaseParams p = small_gas_case(duration);
    p.geometry.thickness = 0.006;
    p.gas.cells_y = 2;
    return p;
  };
  const fs::path whole = fresh_dir("gas3d_whole"), split = fresh_dir("gas3d_split");
  ASSERT_TRUE(run_case(thick(0.008), whole).ok());
  ASSERT_TRUE(run_case(thick(0.00395), split).ok());
  auto resumed = run_case(thick(0.008), split, split / "checkpoint.h5");
  ASSERT_TRUE(resumed.ok()) << resumed.error().to_string();
  expect_same_state(whole / "checkpoint.h5", split / "checkpoint.h5");
  const auto v = read<double>(whole / "checkpoint.h5", "/gas/v");
  ASSERT_EQ(v.size(), 4u * 3u * 20u);
  double v_max = 0.0;
  for (double x : v) v_max = std::max(v_max, std::abs(x));
  EXPECT_GT(v_max, 0.0) << "the gas moves through the thickness";
  for (const char* field : {"/gas/u", "/gas/v", "/gas/w", "/gas/pressure", "/gas/temperature"})
    EXPECT_EQ(read<double>(whole / "checkpoint.h5", field),
              read<double>(split / "checkpoint.h5", field))
        << field;
  const auto a = read<double>(whole / "results.h5", "/timeseries/pressure_drop");
  const auto b = read<double>(split / "results.h5", "/timeseries/pressure_drop");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k)  // NaN (no gas yet) equals NaN here
    EXPECT_TRUE(a[k] == b[k] || (std::isnan(a[k]) && std::isnan(b[k]))) << k;
}

TEST(Restart, PressureSamplesAreTheFieldsDeltaPAtTheirTimes) {
  const fs::path dir = fresh_dir("pressure_signal");
  ASSERT_TRUE(run_case(small_gas_case(0.008), dir).ok());
  const fs::path r = dir / "results.h5";
  const auto t = read<double>(r, "/pressure_signal/time");
  const auto dp = read<double>(r, "/pressure_signal/pressure_drop");
  ASSERT_EQ(t.size(), dp.size());
  ASSERT_GE(t.size(), 2u);
  EXPECT_NEAR(t[0], 0.001 + 1e-4, 1e-12) << "the first gas step's end";
  for (std::size_t k = 1; k < t.size(); ++k) EXPECT_NEAR(t[k] - t[k - 1], 2e-4, 1e-12);
  // Where a frame falls on a sample's time, the frame's ΔP is the sample's.
  const auto frame_t = read<double>(r, "/timeseries/time");
  const auto frame_dp = read<double>(r, "/timeseries/pressure_drop");
  int matched = 0;
  for (std::size_t j = 0; j < frame_t.size(); ++j)
    for (std::size_t k = 0; k < t.size(); ++k)
      if (std::abs(frame_t[j] - t[k]) < 1e-12) {
        EXPECT_EQ(frame_dp[j], dp[k]) << "t = " << t[k];
        ++matched;
      }
  EXPECT_GE(matched, 2);
}

// Past half a second of gas the defluidization index reads the spread of ΔP over the last
// 0.5 s (stats/pressure_spread.h): the split run stops with a full window, which the
// checkpoint must carry for the resumed run's index to equal the uninterrupted one.
TEST(Restart, CarriesThePressureWindowOfTheDefluidizationIndex) {
  auto at = [](double duration) {
    params::CaseParams p = small_gas_case(duration);
    p.numerics.dem_time_step = 2e-6;
    p.output.stats_interval = 0.01;
    p.output.snapshot_interval = 0.0;
    p.output.checkpoint_interval = 0.0;
    return p;
  };
  const fs::path whole = fresh_dir("window_whole"), split = fresh_dir("window_split");
  ASSERT_TRUE(run_case(at(0.65), whole).ok());
  ASSERT_TRUE(run_case(at(0.549), split).ok());  // stops on the frame at 0.55 s
  const auto window = read<double>(split / "checkpoint.h5", "/pressure_window/time");
  ASSERT_GE(window.size(), 50u) << "half a second of frames every 0.01 s";
  EXPECT_GT(window.back() - window.front(), 0.48);
  auto resumed = run_case(at(0.65), split, split / "checkpoint.h5");
  ASSERT_TRUE(resumed.ok()) << resumed.error().to_string();
  const auto a = read<double>(whole / "results.h5", "/timeseries/defluidization_index");
  const auto b = read<double>(split / "results.h5", "/timeseries/defluidization_index");
  ASSERT_EQ(a.size(), 67u);  // every 0.01 s from 0 to 0.65 s, and the end at 0.651 s
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k)
    EXPECT_TRUE(a[k] == b[k] || (std::isnan(a[k]) && std::isnan(b[k]))) << k;
  // The window at the end reaches back across the restart.
  for (const char* field : {"/pressure_window/time", "/pressure_window/ratio"})
    EXPECT_EQ(read<double>(whole / "checkpoint.h5", field),
              read<double>(split / "checkpoint.h5", field))
        << field;
}

// The same bed hot (spheres at 130 °C, gas at 140 °C: μ_p of order 1e5 Pa s) with heat and
// bridges judged continuously, and the glued body of small_case: at the split, 7.5 ms after
// gas-on, bridges are growing in many contacts and an agglomerate exists, so the restart must
// carry the necks and δmax of every contact, the bodies, the temperatures and the energy ledger.
params::CaseParams hot_case(double duration) {
  params::CaseParams p = small_gas_case(duration);
  p.energy.enabled = true;
  p.bridges.enabled = true;
  p.bridges.judgement = params::BridgeJudgement::kContinuous;
  p.insertion.region_max = Vec3(p.geometry.width, p.geometry.thickness, 0.045);
  p.settling.duration = 0.03;  // a packed bed: many contacts
  p.gas.inlet_temperature = 413.15;
  for (auto& species : p.insertion.species) species.temperature = 403.15;
  return p;
}

TEST(Restart, WithHeatBridgesAndAgglomeratesEqualsTheUninterruptedRun) {
  const fs::path whole = fresh_dir("hot_whole"), split = fresh_dir("hot_split");
  auto first = run_case(hot_case(0.008), whole);
  ASSERT_TRUE(first.ok()) << first.error().to_string();
  // Step 67500: on a frame (900 steps), mid CFD step (settling ends at 60000).
  ASSERT_TRUE(run_case(hot_case(0.00375), split).ok());
  const auto bridges_at_split = read<std::int64_t>(split / "results.h5", "/timeseries/bridges");
  const auto bodies_at_split =
      read<std::int64_t>(split / "results.h5", "/timeseries/agglomerate_count");
  ASSERT_FALSE(bridges_at_split.empty());
  EXPECT_GT(bridges_at_split.back(), 0) << "bridges grow when the run is split";
  EXPECT_GE(bodies_at_split.back(), 1) << "an agglomerate exists when the run is split";
  auto resumed = run_case(hot_case(0.008), split, split / "checkpoint.h5");
  ASSERT_TRUE(resumed.ok()) << resumed.error().to_string();
  expect_same_state(whole / "checkpoint.h5", split / "checkpoint.h5");
  for (const char* field : {"/particles/temperature", "/pairs/neck_squared", "/pairs/delta_max",
                            "/gas/temperature", "/bodies/mass"})
    EXPECT_EQ(read<double>(whole / "checkpoint.h5", field),
              read<double>(split / "checkpoint.h5", field))
        << field;
  for (const char* column :
       {"/timeseries/agglomerate_count", "/timeseries/sintered_pairs", "/timeseries/bridges"})
    EXPECT_EQ(read<std::int64_t>(whole / "results.h5", column),
              read<std::int64_t>(split / "results.h5", column))
        << column;
  EXPECT_EQ(read<double>(whole / "results.h5", "/timeseries/mean_particle_temperature"),
            read<double>(split / "results.h5", "/timeseries/mean_particle_temperature"));
  EXPECT_EQ(read<std::int64_t>(whole / "results.h5", "/distributions/contact_time/counts"),
            read<std::int64_t>(split / "results.h5", "/distributions/contact_time/counts"));
}

// A run stopped before its end (a signal, a server drain) has not ended: results.h5 keeps the
// job state RUNNING, with the time it stopped; the restart that finishes it writes SUCCEEDED.
TEST(Restart, AnInterruptedRunStaysRunningUntilItsRestartFinishes) {
  struct StopAfterThreeFrames : sim::Observer {
    std::stop_source source;
    int frames = 0;
    void on_frame(const stats::FrameStats&, const sim::Progress&) override {
      if (++frames == 3) source.request_stop();
    }
  } observer;
  const fs::path dir = fresh_dir("interrupted");
  sim::RunOptions o;
  o.output_dir = dir;
  o.threads = 1;
  o.case_json = "{}";
  auto stopped = sim::run(small_case(0.008), o, observer, observer.source.get_token());
  ASSERT_TRUE(stopped.ok()) << stopped.error().to_string();
  EXPECT_EQ(stopped->status, sim::RunStatus::kStopped);
  {
    auto file = io::Hdf5File::open(dir / "results.h5");
    ASSERT_TRUE(file.ok());
    EXPECT_EQ(file->read_attribute<std::string>("/", "status").value(), "RUNNING");
    EXPECT_EQ(file->read_attribute<double>("/", "interrupted_at_s").value(), stopped->time);
  }
  ASSERT_TRUE(run_case(small_case(0.008), dir, dir / "checkpoint.h5").ok());
  auto finished = io::Hdf5File::open(dir / "results.h5");
  EXPECT_EQ(finished->read_attribute<std::string>("/", "status").value(), "SUCCEEDED");
}

TEST(Restart, SameCaseAndSeedGiveIdenticalResults) {
  const fs::path a = fresh_dir("same_a"), b = fresh_dir("same_b");
  ASSERT_TRUE(run_case(small_case(0.002), a).ok());
  ASSERT_TRUE(run_case(small_case(0.002), b).ok());
  expect_same_state(a / "checkpoint.h5", b / "checkpoint.h5");
  params::CaseParams other = small_case(0.002);
  other.seed = 99;
  const fs::path c = fresh_dir("other_seed");
  ASSERT_TRUE(run_case(other, c).ok());
  EXPECT_NE(read<Vec3>(a / "checkpoint.h5", "/particles/position"),
            read<Vec3>(c / "checkpoint.h5", "/particles/position"));
}

TEST(Restart, InvalidCaseIsRefusedWithItsFields) {
  params::CaseParams p = small_case(0.001);
  p.numerics.dem_time_step = 1e-3;           // beyond the stability limit 2/ω0
  p.agglomerates.glue_groups = {{0, 5000}};  // no sphere 5000
  auto result = run_case(p, fresh_dir("invalid"));
  ASSERT_FALSE(result.ok());
  EXPECT_GE(result.error().fields.size(), 2u);
  EXPECT_NE(result.error().to_string().find("numerics.dem_time_step"), std::string::npos)
      << result.error().to_string();
  EXPECT_NE(result.error().to_string().find("5000"), std::string::npos);
}
