// The server's cost calibration (server/worker/cost_calibration.h): a fresh data directory is
// calibrated in the background and the model stored; a second start on the same data reads it
// instead of calibrating; a model of another machine is replaced; finished jobs refine it.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "server/worker/cost_calibration.h"

using namespace hotbed;
using namespace hotbed::server;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

bool wait_for_model(const CostCalibration& c) {
  for (int k = 0; k < 600 && !c.model(); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  return c.model().has_value();
}

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

params::CaseParams paper_case() {
  params::CaseParams p;
  p.insertion.species = {params::SpeciesParams{2500, 1.0e-3, 0, 368.15},
                         params::SpeciesParams{2500, 0.8e-3, 0, 368.15}};
  return p;
}

}  // namespace

TEST(CostCalibration, CalibratesOnceStoresAndReloads) {
  const fs::path dir = fresh_dir("hotbed_cost_calibration_test");
  {
    CostCalibration c(dir, 1);
    ASSERT_TRUE(wait_for_model(c));
    const auto seconds = c.estimate(paper_case(), 5000);
    ASSERT_TRUE(seconds.has_value());
    EXPECT_GT(*seconds, 0.0);
  }
  const std::string stored = read(dir / "cost_model.txt");
  EXPECT_NE(stored.find("machine " + sim::machine_key()), std::string::npos) << stored;
  EXPECT_NE(stored.find("rate 1 "), std::string::npos) << stored;
  // The next start reads the file: the model is there at once, with the same rates.
  CostCalibration again(dir, 1);
  ASSERT_TRUE(again.model().has_value());
  EXPECT_EQ(sim::cost_model_text(*again.model(), sim::machine_key()), stored);
}

TEST(CostCalibration, AnotherMachinesModelIsReplaced) {
  const fs::path dir = fresh_dir("hotbed_cost_calibration_other");
  {
    std::ofstream out(dir / "cost_model.txt");
    out << "machine elsewhere / other cpu / 96 cores\nrate 1 1 1\ncorrection 1 0\n";
  }
  CostCalibration c(dir, 1);
  ASSERT_TRUE(wait_for_model(c));
  EXPECT_NE(c.model()->rates[0].dem_seconds_per_step, 1.0) << "measured, not the file's 1 s";
  EXPECT_NE(read(dir / "cost_model.txt").find(sim::machine_key()), std::string::npos);
}

TEST(CostCalibration, CompletedJobsRefineTheStoredCorrection) {
  const fs::path dir = fresh_dir("hotbed_cost_calibration_refine");
  CostCalibration c(dir, 1);
  ASSERT_TRUE(wait_for_model(c));
  params::CaseParams p = paper_case();
  const double estimated = *c.estimate(p, 5000);
  sim::RunSummary summary;
  summary.steps = 4000000;
  summary.particle_steps = 5000LL * summary.steps;
  summary.wall_seconds = 2.0 * estimated;  // the job took twice the estimate
  c.job_completed(p, summary);
  EXPECT_NEAR(c.model()->correction, 2.0, 1e-12);
  EXPECT_NEAR(*c.estimate(p, 5000), 2.0 * estimated, 1e-9 * estimated);
  EXPECT_NE(read(dir / "cost_model.txt").find("correction 2 1"), std::string::npos);
}
