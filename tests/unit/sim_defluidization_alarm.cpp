// A bed with gas well below its minimum fluidization velocity is a defluidized bed: the gas
// carries a fraction of its weight, no bubbles, the bottom layer at rest. The index says so
// (≥ 0.5) and one alarm is raised, once, not every frame; before gas-on the index is NaN. A
// packed bed that the gas lifts reads as held for a moment at gas-on (ΔP above its weight, no
// bubbles): no alarm in that grace period.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "hotbed/io/hdf5_file.h"
#include "hotbed/sim/run.h"
#include "hotbed/stats/defluidization.h"
#include "run_in_fresh_dir.h"

using namespace hotbed;
namespace fs = std::filesystem;

namespace {

class Alarms : public sim::Observer {
 public:
  void on_alarm(const sim::Alarm& alarm) override { raised.push_back(alarm); }
  std::vector<sim::Alarm> raised;
};

params::CaseParams packed_bed(double u, double duration = 0.08) {
  params::CaseParams p;
  p.energy.enabled = p.bridges.enabled = false;
  p.geometry.width = 0.02;
  p.geometry.height = 0.06;
  p.gas.cells_x = 6;
  p.gas.cells_z = 18;
  p.gas.inlet_superficial_velocity = u;
  p.insertion.species = {{150, 1.0e-3, 0, 368.15}, {150, 0.8e-3, 0, 368.15}};
  p.numerics.dem_time_step = 2e-6;
  p.settling.duration = 0.1;
  p.numerics.duration = duration;
  p.output.stats_interval = 0.005;
  p.output.snapshot_interval = 0.0;
  p.output.checkpoint_interval = 0.0;
  return p;
}

}  // namespace

TEST(DefluidizationAlarm, RaisedOnceForABedTheGasCannotCarry) {
  const fs::path dir = fs::temp_directory_path() / "hotbed_defluidization_alarm";
  Alarms alarms;
  auto run = test_support::run_in_fresh_dir(packed_bed(0.1), dir, 1, alarms);
  ASSERT_TRUE(run.ok()) << run.error().to_string();
  ASSERT_EQ(alarms.raised.size(), 1u) << "one alarm, not one per frame";
  EXPECT_GE(alarms.raised[0].index, 0.5);
  EXPECT_EQ(alarms.raised[0].threshold, 0.5);
  EXPECT_GE(alarms.raised[0].time, 0.1 + stats::kAlarmGrace - 1e-9)
      << "only once the gas has flowed for the grace period";
  EXPECT_NE(alarms.raised[0].message.find("defluidization index"), std::string::npos);

  auto f = io::Hdf5File::open(dir / "results.h5");
  ASSERT_TRUE(f.ok());
  const auto time = *f->read<double>("/timeseries/time");
  const auto index = *f->read<double>("/timeseries/defluidization_index");
  const auto ratio = *f->read<double>("/timeseries/pressure_drop_ratio");
  ASSERT_EQ(index.size(), time.size());
  EXPECT_TRUE(std::isnan(index[0]));
  EXPECT_GE(index.back(), 0.5);
  EXPECT_LT(ratio.back(), 0.9) << "0.1 m/s carries only part of the bed";
  fs::remove_all(dir);
}

TEST(DefluidizationAlarm, SilentWhileTheGasLiftsAPackedBed) {
  const fs::path dir = fs::temp_directory_path() / "hotbed_defluidization_lift";
  Alarms alarms;
  auto run = test_support::run_in_fresh_dir(packed_bed(1.3, 0.15), dir, 1, alarms);
  ASSERT_TRUE(run.ok()) << run.error().to_string();
  auto f = io::Hdf5File::open(dir / "results.h5");
  ASSERT_TRUE(f.ok());
  const auto time = *f->read<double>("/timeseries/time");
  const auto index = *f->read<double>("/timeseries/defluidization_index");
  double at_gas_on = 0.0, later = 0.0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (std::isnan(index[i])) continue;
    double& peak = time[i] < 0.1 + stats::kAlarmGrace ? at_gas_on : later;
    peak = std::max(peak, index[i]);
  }
  EXPECT_GE(at_gas_on, 0.5) << "the packed bed reads as held at gas-on";
  EXPECT_LT(later, 0.5) << "and bubbles once lifted";
  EXPECT_TRUE(alarms.raised.empty()) << alarms.raised.front().message;
  fs::remove_all(dir);
}
