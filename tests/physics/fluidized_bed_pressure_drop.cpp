// PHYSICS.md §9 item 9: the reference bed (2500 × 1.0 mm + 2500 × 0.8 mm PE spheres, 0.06 m
// wide, 1 mm thick) settled, then fluidized at U = 0.75 m/s (4 Umf) below the softening point
// (no heat, no bridges). Once fluidized the gas carries the whole bed, so the time-averaged
// pressure drop (net of the gas head) equals its weight per area, W/A = 297.7 Pa, within 5 %
// (the PHYSICS.md tolerance: ΔP of a bubbling bed fluctuates by several percent from frame to
// frame, and the reported ΔP is less than W/A by the gas displaced by the spheres, 0.3 Pa);
// bubbles form (bubble_fraction > 0) and the bed expands above its packed height.
//
// Through sim::run and results.h5, as a user runs it. The DEM step is 2e-6 s, the upper end
// of the accurate range (PHYSICS.md §2), with 50 sub-steps per CFD step of 1e-4 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <vector>

#include "hotbed/io/hdf5_file.h"
#include "hotbed/sim/run.h"
#include "run_in_fresh_dir.h"
#include "two_body_setup.h"

using namespace hotbed;
namespace fs = std::filesystem;

namespace {

constexpr double kSettle = 0.3;       // [s]
constexpr double kFluidize = 0.6;     // [s]
constexpr double kAverageFrom = 0.2;  // [s] after gas-on: the start-up transient is over

params::CaseParams reference_bed() {
  params::CaseParams p;  // the paper preset
  p.seed = 2024;
  p.insertion.species = {{2500, 1.0e-3, 0, 368.15}, {2500, 0.8e-3, 0, 368.15}};
  p.insertion.region_min = Vec3(0.0, 0.0, 0.0);
  p.insertion.region_max = Vec3(0.06, 0.001, 0.12);
  p.energy.enabled = false;
  p.bridges.enabled = false;
  p.numerics.dem_time_step = 2e-6;
  p.numerics.cfd_time_step = 1e-4;
  p.numerics.duration = kFluidize;
  p.settling.duration = kSettle;
  p.output.stats_interval = 0.005;
  p.output.snapshot_interval = 0.0;
  p.output.checkpoint_interval = 0.0;
  return p;
}

}  // namespace

TEST(FluidizedBed, TimeAveragedPressureDropEqualsBedWeight) {
  const fs::path dir = fs::temp_directory_path() / "hotbed_fluidized_bed";
  auto run = test_support::run_in_fresh_dir(reference_bed(), dir, 2);
  ASSERT_TRUE(run.ok()) << run.error().to_string();

  auto file = io::Hdf5File::open(dir / "results.h5");
  ASSERT_TRUE(file.ok());
  const auto time = *file->read<double>("/timeseries/time");
  const auto dp = *file->read<double>("/timeseries/pressure_drop");
  const auto ratio = *file->read<double>("/timeseries/pressure_drop_ratio");
  const auto bubbles = *file->read<double>("/timeseries/bubble_fraction");
  const auto height = *file->read<double>("/timeseries/bed_height");

  std::vector<double> dp_avg, ratio_avg;
  double max_bubbles = 0.0, packed_height = 0.0, max_height = 0.0;
  for (std::size_t k = 0; k < time.size(); ++k) {
    if (time[k] <= kSettle) packed_height = height[k];  // the last settling frame
    if (time[k] < kSettle + kAverageFrom) continue;
    dp_avg.push_back(dp[k]);
    ratio_avg.push_back(ratio[k]);
    max_bubbles = std::max(max_bubbles, bubbles[k]);
    max_height = std::max(max_height, height[k]);
  }
  ASSERT_GE(dp_avg.size(), 70u);
  const double mean_dp = std::accumulate(dp_avg.begin(), dp_avg.end(), 0.0) / dp_avg.size();
  const double mean_ratio =
      std::accumulate(ratio_avg.begin(), ratio_avg.end(), 0.0) / ratio_avg.size();
  std::printf(
      "time-averaged dP %.2f Pa (ratio %.4f) over %zu frames; packed bed %.4f m, "
      "highest %.4f m; largest bubble fraction %.3f\n",
      mean_dp, mean_ratio, dp_avg.size(), packed_height, max_height, max_bubbles);
  EXPECT_NEAR(mean_dp, 297.7, 0.05 * 297.7);
  EXPECT_NEAR(mean_ratio, 1.0, 0.05);
  EXPECT_GT(max_bubbles, 0.0) << "no bubble formed";
  EXPECT_GT(max_height, 1.1 * packed_height) << "the bed did not expand";
  fs::remove_all(dir);
}
