#pragma once
// What a case costs in wall time on this machine: a model of this engine's work, calibrated by
// running the engine itself (ValidateCase's estimate, DESIGN.md §5).
//
//   wall ≈ C_dem(T) · (particle-steps with the gas off: settling, DEM-only runs)
//        + C_full(T) · (particle-steps with the gas on: drag, and heat and bridges if on)
//
// C [s per particle-step] for the DEM team size T the engine will use (DemStepper::threads_for),
// measured by calibrate() on a settled bed of the paper's spheres (2000 of them, so that two
// threads share the work as in the paper's bed): C_dem with gas, heat and bridges off, C_full
// with all three on, fluidized at 0.9 m/s. The gas solve itself is a per-CFD-step cost below
// 2 % of a step for the paper's grid and is folded into C_full. Teams of other sizes
// interpolate the measured speed-up linearly. `correction` is the ratio of measured to
// estimated wall time over finished jobs (an exponential average), applied to every estimate.

#include <cstdint>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/params/case_params.h"

namespace hotbed::sim {

/// Measured costs at one DEM team size.
struct CostRates {
  int team = 1;                        ///< DEM threads [-]
  double dem_seconds_per_step = 0.0;   ///< C_dem [s per particle-step]
  double full_seconds_per_step = 0.0;  ///< C_full [s per particle-step]
};

struct CostModel {
  std::vector<CostRates> rates;  ///< by increasing team size; at least one
  double correction = 1.0;       ///< measured / estimated wall time of finished jobs [-]
  int jobs_seen = 0;             ///< finished jobs folded into `correction`

  /// The rates at team size `team`, interpolated between the calibrated ones.
  CostRates at(int team) const;
};

/// The rates of this engine on the project's 2-core x86-64 machine (docs/performance.md, the
/// calibration bed at teams of 1 and 2), no correction: a server's estimates until its own
/// calibration is done, so that even its first answers tell the DEM-only phases from the
/// coupled ones and one thread from two.
CostModel built_in_cost_model();

/// A case's work by phase.
struct CaseWork {
  std::int64_t dem_particle_steps = 0;   ///< with the gas off
  std::int64_t full_particle_steps = 0;  ///< with the gas on
  int team = 1;                          ///< DEM threads the engine will use
};

/// The work of `p` with `particles` spheres run with `threads` requested threads (0: all).
CaseWork case_work(const params::CaseParams& p, std::int64_t particles, int threads);

/// Estimated wall seconds of the work under the model (correction applied).
double estimate_seconds(const CostModel& model, const CaseWork& work);

/// The calibration bed: 2000 spheres of the paper's sizes (1000 of 1.0 mm, 1000 of 0.8 mm)
/// settled 0.4 s in a 30 × 1 × 90 mm bed, as a particle CSV (cases/calibration/, embedded).
std::string_view calibration_bed_csv();

/// The calibration case on the bed stored at `bed_csv`: DEM only (`full` false), or with gas,
/// heat and bridges on, the gas at 0.9 m/s (about twice the bed's Umf) and 130 °C.
params::CaseParams calibration_case(bool full, const std::string& bed_csv);

/// The calibration bed at team size `team`: C_dem and C_full measured by running the engine in
/// `scratch_dir` (created and emptied), a few seconds on this machine; an Error when `stop` is
/// requested meanwhile.
Result<CostRates> calibrate(int team, const std::string& scratch_dir, std::stop_token stop = {});

/// Folds one finished job (its estimated and measured wall seconds) into model.correction.
void refine(CostModel& model, double estimated_seconds, double measured_seconds);

/// The model as text lines and back (stored with the server's data):
///   machine <key> / rate <team> <C_dem> <C_full> / correction <factor> <jobs>
/// `machine` names the CPU it was calibrated on; a model of another machine is refused.
std::string cost_model_text(const CostModel& model, const std::string& machine);
Result<CostModel> parse_cost_model(const std::string& text, const std::string& machine);

/// CPU model, logical cores and host name: a key for "the same machine".
std::string machine_key();

}  // namespace hotbed::sim
