// A ramped gas inlet (gas/inlet_ramp.h): the velocity the distributor gives rises as
// U · min(1, t/t_ramp) after gas-on, read back from results.h5 at frames before, during and
// after the ramp; the gas energy solver checks every step that the gas field's inlet flux is
// its own U A, so a ramp that reached the momentum solver only would fail the run. Without a
// ramp the inlet is U from the first gas step.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <utility>
#include <vector>

#include "hotbed/gas/inlet_ramp.h"
#include "hotbed/io/hdf5_file.h"
#include "hotbed/sim/run.h"
#include "run_in_fresh_dir.h"

using namespace hotbed;
namespace fs = std::filesystem;

namespace {

constexpr double kSettle = 0.02;  // [s]
constexpr double kRamp = 0.03;    // [s]
constexpr double kU = 0.6;        // [m/s]

params::CaseParams small_bed(double ramp) {
  params::CaseParams p;
  p.bridges.enabled = false;
  p.geometry.width = 0.02;
  p.geometry.height = 0.06;
  p.gas.cells_x = 6;
  p.gas.cells_z = 18;
  p.gas.inlet_superficial_velocity = kU;
  p.gas.inlet_velocity_ramp = ramp;
  p.insertion.species = {{60, 1.0e-3, 0, 368.15}, {60, 0.8e-3, 0, 368.15}};
  p.numerics.dem_time_step = 2e-6;
  p.settling.duration = kSettle;
  p.numerics.duration = 0.05;
  p.output.stats_interval = 0.005;
  p.output.snapshot_interval = 0.0;
  p.output.checkpoint_interval = 0.0;
  return p;
}

/// The case run into `dir`: its frames' times and inlet velocities from results.h5.
std::pair<std::vector<double>, std::vector<double>> inlet_series(const params::CaseParams& p,
                                                                 const fs::path& dir) {
  auto run = test_support::run_in_fresh_dir(p, dir, 1);
  EXPECT_TRUE(run.ok()) << run.error().to_string();
  auto file = io::Hdf5File::open(dir / "results.h5");
  if (!run.ok() || !file.ok()) return {};
  auto time = file->read<double>("/timeseries/time");
  auto inlet = file->read<double>("/timeseries/inlet_superficial_velocity");
  if (!time.ok() || !inlet.ok()) {
    ADD_FAILURE() << "results.h5 has no inlet velocity column";
    return {};
  }
  return {*time, *inlet};
}

}  // namespace

TEST(InletRamp, RisesLinearlyToTheFullVelocity) {
  EXPECT_DOUBLE_EQ(gas::ramped_inlet_velocity(kU, kRamp, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(gas::ramped_inlet_velocity(kU, kRamp, 0.25 * kRamp), 0.25 * kU);
  EXPECT_DOUBLE_EQ(gas::ramped_inlet_velocity(kU, kRamp, kRamp), kU);
  EXPECT_DOUBLE_EQ(gas::ramped_inlet_velocity(kU, kRamp, 3.0 * kRamp), kU);
  EXPECT_DOUBLE_EQ(gas::ramped_inlet_velocity(kU, 0.0, 0.0), kU);  // no ramp: U at once
}

TEST(InletRamp, TheRunsInletFollowsTheRampAndTheEnergyBalanceAgrees) {
  const params::CaseParams p = small_bed(kRamp);
  const auto [time, inlet] = inlet_series(p, fs::temp_directory_path() / "hotbed_inlet_ramp");
  ASSERT_EQ(time.size(), inlet.size());
  ASSERT_FALSE(time.empty());
  // A frame reports the inlet of the latest gas step, which ends at most one CFD step after
  // the frame's time.
  const double one_step = kU * p.numerics.cfd_time_step / kRamp;
  int before = 0, during = 0, after = 0;
  for (std::size_t n = 0; n < time.size(); ++n) {
    const double since = time[n] - kSettle;
    if (since < 1e-9) {
      EXPECT_EQ(inlet[n], 0.0) << "no gas flows while settling, t = " << time[n];
      ++before;
    } else if (since < kRamp - 1e-9) {
      EXPECT_NEAR(inlet[n], kU * since / kRamp, one_step * 1.01) << "t = " << time[n];
      EXPECT_GT(inlet[n], 0.0);
      EXPECT_LT(inlet[n], kU);
      ++during;
    } else {
      EXPECT_DOUBLE_EQ(inlet[n], kU) << "t = " << time[n];
      ++after;
    }
  }
  EXPECT_GE(before, 2);
  EXPECT_GE(during, 4);
  EXPECT_GE(after, 2);
}

TEST(InletRamp, WithoutARampTheInletIsFullFromGasOn) {
  params::CaseParams p = small_bed(0.0);
  p.numerics.duration = 0.01;
  const auto [time, inlet] = inlet_series(p, fs::temp_directory_path() / "hotbed_inlet_no_ramp");
  ASSERT_EQ(time.size(), inlet.size());
  ASSERT_FALSE(time.empty());
  for (std::size_t n = 0; n < time.size(); ++n)
    EXPECT_EQ(inlet[n], time[n] > kSettle + 1e-9 ? kU : 0.0) << "t = " << time[n];
}
