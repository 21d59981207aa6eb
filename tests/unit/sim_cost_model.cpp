// The engine's cost model (sim/cost_model.h): the work of a case by phase, the estimate from
// calibrated rates, the interpolation between team sizes, the refinement by finished jobs, the
// stored text, and a real calibration of this machine.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "hotbed/particles/insertion.h"
#include "hotbed/sim/cost_model.h"
#include "hotbed/sim/dem_stepper.h"
#include "hotbed/sim/simulation_state.h"
#include "hotbed/stats/frame_stats.h"

using namespace hotbed;
using namespace hotbed::sim;

namespace {

CostModel two_rates() {
  CostModel m;
  m.rates = {{1, 1e-7, 2e-7}, {2, 0.6e-7, 1.2e-7}};
  return m;
}

}  // namespace

TEST(CostModel, WorkSplitsIntoDemAndFullPhases) {
  params::CaseParams p;  // settling 1 s and 1 s of gas at 5e-7 s
  const CaseWork w = case_work(p, 5000, 2);
  EXPECT_EQ(w.dem_particle_steps, 5000LL * 2000000);
  EXPECT_EQ(w.full_particle_steps, 5000LL * 2000000);
  EXPECT_EQ(w.team, 2);
  p.gas.enabled = false;  // a DEM-only run is DEM throughout
  const CaseWork dem = case_work(p, 5000, 2);
  EXPECT_EQ(dem.dem_particle_steps, 5000LL * 4000000);
  EXPECT_EQ(dem.full_particle_steps, 0);
  EXPECT_EQ(case_work(p, 600, 2).team, 1) << "below 1000 spheres per thread the team is one";
}

TEST(CostModel, EstimateAddsThePhasesAtTheTeamsRates) {
  CostModel m = two_rates();
  CaseWork w{1000000, 3000000, 2};
  EXPECT_DOUBLE_EQ(estimate_seconds(m, w), 1e6 * 0.6e-7 + 3e6 * 1.2e-7);
  w.team = 1;
  EXPECT_DOUBLE_EQ(estimate_seconds(m, w), 1e6 * 1e-7 + 3e6 * 2e-7);
  m.correction = 1.5;
  EXPECT_DOUBLE_EQ(estimate_seconds(m, w), 1.5 * (1e6 * 1e-7 + 3e6 * 2e-7));
}

TEST(CostModel, TeamSizesBetweenCalibratedOnesInterpolateTheSpeed) {
  CostModel m;
  m.rates = {{1, 1e-7, 2e-7}, {4, 0.25e-7, 0.5e-7}};
  // Speeds 1e7 and 4e7 particle-steps/s at 1 and 4 threads: 2e7 at 2 threads (a third of the way).
  EXPECT_NEAR(1.0 / m.at(2).dem_seconds_per_step, 2e7, 1.0);
  EXPECT_EQ(m.at(8).dem_seconds_per_step, 0.25e-7) << "beyond the largest: its rate";
  EXPECT_EQ(m.at(1).full_seconds_per_step, 2e-7);
}

TEST(CostModel, BuiltInRatesTellPhasesAndTeamsApart) {
  // What a server estimates before its own calibration is done.
  const CostModel m = built_in_cost_model();
  ASSERT_EQ(m.rates.size(), 2u);
  EXPECT_EQ(m.correction, 1.0);
  for (const CostRates& r : m.rates) {
    EXPECT_GT(r.dem_seconds_per_step, 1e-9);  // no engine does a particle-step in a nanosecond
    EXPECT_LT(r.dem_seconds_per_step, r.full_seconds_per_step) << "gas, heat, bridges cost";
  }
  EXPECT_LT(m.at(2).dem_seconds_per_step, m.at(1).dem_seconds_per_step) << "two threads help";
  params::CaseParams p;  // the paper's case: 1 s of DEM-only settling, then the full model
  const CaseWork w = case_work(p, 5000, 2);
  EXPECT_DOUBLE_EQ(
      estimate_seconds(m, w),
      static_cast<double>(w.dem_particle_steps) * m.rates[1].dem_seconds_per_step +
          static_cast<double>(w.full_particle_steps) * m.rates[1].full_seconds_per_step);
}

TEST(CostModel, FinishedJobsRefineTheCorrection) {
  CostModel m = two_rates();
  refine(m, 100.0, 150.0);  // the first job sets it
  EXPECT_DOUBLE_EQ(m.correction, 1.5);
  EXPECT_EQ(m.jobs_seen, 1);
  // The next estimate already includes 1.5: a job that took what was estimated moves it back
  // by a weight of 0.3 towards 1.5 · 1.0.
  refine(m, 150.0, 150.0);
  EXPECT_DOUBLE_EQ(m.correction, 1.5);
  refine(m, 150.0, 75.0);  // twice as fast as estimated: raw ratio 0.75
  EXPECT_DOUBLE_EQ(m.correction, 0.7 * 1.5 + 0.3 * 0.75);
  const CostModel before = m;
  refine(m, 2.0, 4.0);  // a job under 5 s says little: ignored
  EXPECT_EQ(m.correction, before.correction);
  EXPECT_EQ(m.jobs_seen, before.jobs_seen);
}

TEST(CostModel, StoredTextRoundTripsAndNamesItsMachine) {
  CostModel m = two_rates();
  m.correction = 1.25;
  m.jobs_seen = 3;
  const std::string text = cost_model_text(m, "host / cpu / 2 cores");
  auto back = parse_cost_model(text, "host / cpu / 2 cores");
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ(back->rates.size(), 2u);
  EXPECT_EQ(back->rates[1].team, 2);
  EXPECT_EQ(back->rates[1].full_seconds_per_step, 1.2e-7);
  EXPECT_EQ(back->correction, 1.25);
  EXPECT_EQ(back->jobs_seen, 3);
  auto other = parse_cost_model(text, "another / cpu / 64 cores");
  ASSERT_FALSE(other);
  EXPECT_NE(other.error().message.find("another machine"), std::string::npos);
  EXPECT_FALSE(parse_cost_model(text + "rate 1 -1 2\n", "host / cpu / 2 cores"));
  EXPECT_FALSE(parse_cost_model(text + "speed 3\n", "host / cpu / 2 cores"));
}

TEST(CostModel, CalibrationBedIsPackedLikeThePapersBed) {
  // Contacts per sphere near those of the settled paper bed (3.5 sphere and 0.95 wall contacts;
  // the 30 mm bed has 3.1, its side walls taking a larger share): the calibration must time the
  // work of a packed bed, not of a loose fill (under 0.1 contacts per sphere).
  const auto bed = std::filesystem::temp_directory_path() / "hotbed_calibration_bed.csv";
  {
    std::ofstream out(bed);
    out << calibration_bed_csv();
  }
  const params::CaseParams p = calibration_case(false, bed.string());
  auto s =
      SimulationState(Vec3::Zero(), Vec3(p.geometry.width, p.geometry.thickness, p.geometry.height),
                      p.numerics.neighbor_skin);
  ASSERT_TRUE(particles::insert_particles(p, s.particles, "").ok());
  DemStepper stepper(p, 1);
  stepper.prepare(s);
  for (int k = 0; k < 100; ++k) stepper.step(s);
  const auto frame = stats::compute_frame_stats(s.particles, s.pairs, s.walls, 2);
  const double n = static_cast<double>(s.particles.size());
  EXPECT_EQ(n, 2000);
  EXPECT_NEAR(2.0 * frame.contacts / n, 3.1, 0.3);
  EXPECT_NEAR(frame.wall_contacts / n, 0.95, 0.1);
}

TEST(CostModel, CalibrationMeasuresThisMachine) {
  const auto dir = std::filesystem::temp_directory_path() / "hotbed_cost_model_test";
  auto r = calibrate(1, dir.string());
  ASSERT_TRUE(r) << r.error().to_string();
  EXPECT_EQ(r->team, 1);
  // Measured, positive and finite (tests assert nothing about how fast).
  EXPECT_TRUE(std::isfinite(r->dem_seconds_per_step) && r->dem_seconds_per_step > 0.0);
  EXPECT_TRUE(std::isfinite(r->full_seconds_per_step) && r->full_seconds_per_step > 0.0);
  EXPECT_FALSE(std::filesystem::exists(dir / "dem")) << "the scratch runs are removed";
}
