// Settling only prepares the packing (docs/model.md §20): solid bridges grow from its end, as
// the gas flows from it. A bed of hot spheres (130 °C, far above the softening point, where a
// resting contact sinters within a millisecond) settles without a single bridge; once the run
// proper begins, its resting contacts grow necks; with bridges.start_delay_s, only once the
// delay after gas-on is over.
#include <gtest/gtest.h>

#include <filesystem>

#include "hotbed/io/hdf5_file.h"
#include "hotbed/sim/run.h"
#include "run_in_fresh_dir.h"

using namespace hotbed;
namespace fs = std::filesystem;

namespace {

// 120 spheres at 130 °C, settled for `settle` [s] without gas or heat, then run for 0.01 s with
// bridges on; a frame every `stats_interval` [s].
params::CaseParams hot_settling_bed(double settle, double stats_interval) {
  params::CaseParams p;
  p.gas.enabled = p.energy.enabled = false;
  p.bridges.enabled = true;
  p.geometry.width = 0.01;
  p.geometry.height = 0.03;
  p.insertion.species = {{60, 1.0e-3, 0, 403.15}, {60, 0.8e-3, 0, 403.15}};
  p.numerics.dem_time_step = 2e-6;
  p.settling.enabled = true;
  p.settling.duration = settle;
  p.numerics.duration = 0.01;
  p.output.stats_interval = stats_interval;
  p.output.snapshot_interval = 0.0;
  p.output.checkpoint_interval = 0.0;
  return p;
}

}  // namespace

TEST(BridgesAfterSettling, NoNeckGrowsWhileTheBedSettles) {
  constexpr double kSettle = 0.06;
  const params::CaseParams p = hot_settling_bed(kSettle, 0.005);
  const fs::path dir = fs::temp_directory_path() / "hotbed_bridges_after_settling";
  auto run = test_support::run_in_fresh_dir(p, dir);
  ASSERT_TRUE(run.ok()) << run.error().to_string();

  auto f = io::Hdf5File::open(dir / "results.h5");
  ASSERT_TRUE(f.ok());
  const auto time = *f->read<double>("/timeseries/time");
  const auto bridges = *f->read<std::int64_t>("/timeseries/bridges");
  const auto contacts = *f->read<std::int64_t>("/timeseries/contacts");
  ASSERT_EQ(time.size(), bridges.size());
  for (std::size_t k = 0; k < time.size(); ++k) {
    if (time[k] > kSettle + 1e-12) continue;
    EXPECT_EQ(bridges[k], 0) << "a bridge grew during settling, t = " << time[k] << " s";
  }
  EXPECT_GT(contacts.back(), 60) << "the settled bed rests on its contacts";
  EXPECT_GT(bridges.back(), contacts.back() / 2) << "resting hot contacts grow necks";
  fs::remove_all(dir);
}

TEST(BridgesAfterSettling, StartDelayHoldsThemBackAfterGasOn) {
  constexpr double kSettle = 0.06, kDelay = 0.005;
  params::CaseParams p = hot_settling_bed(kSettle, 0.001);
  p.bridges.start_delay = kDelay;
  const fs::path dir = fs::temp_directory_path() / "hotbed_bridges_start_delay";
  auto run = test_support::run_in_fresh_dir(p, dir);
  ASSERT_TRUE(run.ok()) << run.error().to_string();

  auto f = io::Hdf5File::open(dir / "results.h5");
  ASSERT_TRUE(f.ok());
  const auto time = *f->read<double>("/timeseries/time");
  const auto bridges = *f->read<std::int64_t>("/timeseries/bridges");
  ASSERT_EQ(time.size(), bridges.size());
  for (std::size_t k = 0; k < time.size(); ++k) {
    if (time[k] > kSettle + kDelay + 1e-12) continue;
    EXPECT_EQ(bridges[k], 0) << "a bridge grew before the delay was over, t = " << time[k] << " s";
  }
  EXPECT_GT(bridges.back(), 0) << "bridges grow once the delay is over";
  fs::remove_all(dir);
}
