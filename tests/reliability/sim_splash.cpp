// A bed that splashes: 100 fine (0.4 mm) and 100 coarse (1 mm) spheres in a short (25 mm)
// open-top column blown at 2 m/s, above the fines' terminal velocity and below the coarse
// ones', with heat and bridges on. The fines leave through the top
// (sim/elutriation.h); what must hold while they do:
//   every sphere is either in the bed or in the elutriation record, with all its mass;
//   no voidage anywhere is negative, the gas stays finite and no sphere is flung to absurd
//   heights or speeds (before, escaped spheres deposited into the top row, which went to
//   ε ≈ −2, and were shot upward at 2 km/s); ΔP is never negative;
//   the stream's frame counts what results.h5 records; a restart across the spheres' exit
//   equals the uninterrupted run bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <set>
#include <vector>

#include "hdf5_read.h"
#include "hotbed/sim/run.h"
#include "run_in_fresh_dir.h"

using namespace hotbed;
using test_support::read;
namespace fs = std::filesystem;

namespace {

constexpr int kSpheres = 200;
constexpr double kHeight = 0.025;  // [m]

params::CaseParams splashing_bed(double duration) {
  params::CaseParams p;
  p.geometry.width = 0.01;
  p.geometry.height = kHeight;
  p.insertion.species = {{kSpheres / 2, 0.4e-3, 0, 368.15}, {kSpheres / 2, 1.0e-3, 0, 368.15}};
  p.insertion.region_max = Vec3(0.01, 0.001, 0.02);
  p.gas.cells_x = 4;
  p.gas.cells_z = 10;
  p.gas.inlet_superficial_velocity = 2.0;
  p.gas.inlet_temperature = 403.15;
  p.numerics.dem_time_step = 2e-6;
  p.settling.duration = 0.02;
  p.numerics.duration = duration;
  p.output.stats_interval = 0.002;
  p.output.snapshot_interval = 0.01;
  p.output.checkpoint_interval = 0.0;
  return p;
}

struct LastFrame : sim::Observer {
  stats::FrameStats frame;
  void on_frame(const stats::FrameStats& f, const sim::Progress&) override { frame = f; }
};

Result<sim::RunSummary> run_case(const params::CaseParams& p, const fs::path& dir,
                                 const fs::path& restart = {}) {
  return test_support::run_in_dir(p, dir, 2, restart);
}

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

TEST(Splash, SpheresLeaveThroughTheTopAndAreAccountedFor) {
  const fs::path dir = fs::temp_directory_path() / "hotbed_splash";
  LastFrame last;
  auto r = test_support::run_in_fresh_dir(splashing_bed(0.06), dir, 2, last);
  ASSERT_TRUE(r.ok()) << r.error().to_string();
  const fs::path results = dir / "results.h5", checkpoint = dir / "checkpoint.h5";

  const auto ids = read<std::int32_t>(results, "/elutriation/id");
  const auto times = read<double>(results, "/elutriation/time");
  const auto mass_out = read<double>(results, "/elutriation/mass");
  ASSERT_GT(ids.size(), 10u) << "the gas is above the fines' terminal velocity: they leave";
  ASSERT_LT(ids.size(), static_cast<std::size_t>(kSpheres)) << "the coarse ones stay";
  EXPECT_TRUE(std::is_sorted(times.begin(), times.end()));
  EXPECT_GT(times.front(), 0.02) << "none leaves while the bed settles without gas";

  // Every sphere once: in the bed or in the record.
  const auto in_bed = read<std::int32_t>(checkpoint, "/particles/id");
  std::set<std::int32_t> all(in_bed.begin(), in_bed.end());
  all.insert(ids.begin(), ids.end());
  EXPECT_EQ(in_bed.size() + ids.size(), static_cast<std::size_t>(kSpheres));
  EXPECT_EQ(all.size(), static_cast<std::size_t>(kSpheres));
  const double volume =
      kSpheres / 2 * 4.0 / 3.0 * M_PI * (std::pow(0.2e-3, 3) + std::pow(0.5e-3, 3));
  const double mass = 920.0 * volume;
  EXPECT_NEAR(sum(read<double>(checkpoint, "/particles/mass")) + sum(mass_out), mass, 1e-9 * mass);

  // The stream's last frame and the timeseries count the same spheres and mass.
  const auto counted = read<std::int64_t>(results, "/timeseries/elutriated_spheres");
  EXPECT_EQ(counted.back(), static_cast<std::int64_t>(ids.size()));
  EXPECT_EQ(last.frame.elutriated_spheres, static_cast<std::int64_t>(ids.size()));
  EXPECT_NEAR(last.frame.elutriated_mass, sum(mass_out), 1e-15);
  EXPECT_TRUE(std::is_sorted(counted.begin(), counted.end()));

  // The bed that is left: inside the column, at sane speeds, over sane gas.
  for (const Vec3& x : read<Vec3>(checkpoint, "/particles/position"))
    EXPECT_LE(x.z(), kHeight + 2e-3) << "a sphere above the outlet has left";
  for (const Vec3& v : read<Vec3>(checkpoint, "/particles/velocity"))
    EXPECT_LT(v.norm(), 10.0) << "the gas at 3 m/s cannot fling a sphere to 10 m/s";
  for (double eps : read<double>(checkpoint, "/gas/voidage")) EXPECT_GE(eps, 0.0);
  for (double t : read<double>(checkpoint, "/gas/temperature")) EXPECT_TRUE(std::isfinite(t));
  for (double dp : read<double>(results, "/timeseries/pressure_drop"))
    if (!std::isnan(dp)) EXPECT_GE(dp, 0.0) << "the gas pushes the bed up, never down";
  for (double eps : read<double>(results, "/profiles/voidage")) EXPECT_GE(eps, 0.0);

  // Snapshots list the spheres still in the bed, with their ids.
  const auto snapshot_ids = read<std::int32_t>(results, "/snapshots/000008/id");
  EXPECT_EQ(snapshot_ids.size(), in_bed.size());
  EXPECT_TRUE(std::is_sorted(snapshot_ids.begin(), snapshot_ids.end()));
}

TEST(Splash, RestartAcrossTheExitEqualsTheUninterruptedRun) {
  const fs::path whole = fs::temp_directory_path() / "hotbed_splash_whole";
  const fs::path split = fs::temp_directory_path() / "hotbed_splash_split";
  fs::remove_all(whole);
  fs::remove_all(split);
  ASSERT_TRUE(run_case(splashing_bed(0.06), whole).ok());
  ASSERT_TRUE(run_case(splashing_bed(0.05), split).ok());
  const auto left_at_split = read<std::int32_t>(split / "results.h5", "/elutriation/id");
  auto resumed = run_case(splashing_bed(0.06), split, split / "checkpoint.h5");
  ASSERT_TRUE(resumed.ok()) << resumed.error().to_string();
  const auto left = read<std::int32_t>(whole / "results.h5", "/elutriation/id");
  ASSERT_GT(left.size(), left_at_split.size()) << "spheres leave after the split too";
  ASSERT_GT(left_at_split.size(), 0u) << "and before it";
  EXPECT_EQ(read<std::int32_t>(split / "results.h5", "/elutriation/id"), left);
  EXPECT_EQ(read<double>(split / "results.h5", "/elutriation/time"),
            read<double>(whole / "results.h5", "/elutriation/time"));
  for (const char* field : {"/particles/position", "/particles/velocity"})
    EXPECT_EQ(read<Vec3>(split / "checkpoint.h5", field),
              read<Vec3>(whole / "checkpoint.h5", field))
        << field;
  EXPECT_EQ(read<double>(split / "checkpoint.h5", "/gas/pressure"),
            read<double>(whole / "checkpoint.h5", "/gas/pressure"));
}

}  // namespace
