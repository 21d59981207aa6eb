#pragma once
// What the service checks in a case before it queues it (SubmitJob) or reports on it
// (ValidateCase): the engine's own checks (casefile::to_params, params::validate), the physics
// parts this build lacks, the server's case limits, and the cost estimate. Pure functions of
// the case, the limits and a throughput figure, so they are tested without a server.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/params/case_params.h"
#include "hotbed/v1/case.pb.h"

namespace hotbed::server {

/// The case limits of ServerLimits (service.proto); 0 means no limit.
// The defaults bound what one machine can hold and finish (docs/operations.md): 10⁶ spheres
// is 0.4 GB of engine memory and 200 times the paper's bed; 10⁹ DEM steps is 500 s of the
// paper's bed at its step of 5e-7 s, about a year on one core at 1e7 particle-steps/s.
// An operator sets any of them per server; 0 lifts a limit.
struct CaseLimits {
  std::int64_t max_particles = 1'000'000;      ///< spheres in one case [-]
  double max_simulated_time_s = 1000.0;        ///< settling plus duration [s]
  std::int64_t max_dem_steps = 1'000'000'000;  ///< DEM steps of settling plus duration [-]
  std::int64_t max_cells = 1'000'000;          ///< gas cells, cells_x × cells_y × cells_z [-]
  std::int64_t max_output_bytes = 100'000'000'000;  ///< estimated size of a job's artifacts
  int max_queued_jobs = 10'000;  ///< jobs QUEUED at once, over every identity [-]
};

/// The throughput assumed while nothing has been measured and the cost model is not calibrated
/// yet (the first seconds after a server's first start) [particle-steps/s]: the full model at
/// one thread on a 2-core x86-64 machine (docs/performance.md, 9.6e6–1.0e7).
inline constexpr double kBuiltInParticleStepsPerS = 1.0e7;

/// Engine memory per sphere, SoA fields, neighbor and contact lists together [bytes].
inline constexpr std::int64_t kBytesPerParticle = 400;

/// CostEstimate of service.proto as plain numbers.
struct CaseCost {
  std::int64_t particles = 0;       ///< spheres [-]
  std::int64_t cells = 0;           ///< gas cells; 0 with the gas off [-]
  std::int64_t dem_steps = 0;       ///< settling included [-]
  std::int64_t particle_steps = 0;  ///< particles × dem_steps [particle-steps]
  std::int64_t memory_bytes = 0;    ///< peak engine memory [bytes]
  std::int64_t output_bytes = 0;    ///< every artifact at the end of the run [bytes]
  double simulated_time_s = 0.0;    ///< settling plus duration [s]
  double wall_seconds_estimate = 0.0;
  double throughput_particle_steps_per_s = 0.0;
  bool throughput_measured = false;
};

/// Everything found about one case. Field paths start with "case_spec.".
struct CaseCheck {
  std::vector<FieldError> violations;  ///< case problems, missing parts and limits together
  std::vector<FieldError> warnings;
  bool case_valid = false;       ///< the case itself converts and validates (limits aside)
  params::CaseParams params;     ///< meaningful when case_valid
  std::optional<CaseCost> cost;  ///< present when case_valid
};

/// Checks `spec`. Relative particle files are taken from `base_dir`; a particle file path that
/// is absolute or climbs out of it ("..") is refused, since the case comes from a client.
/// `measured_throughput` [particle-steps/s] <= 0 means nothing measured yet.
CaseCheck check_case(const v1::CaseSpec& spec, const std::filesystem::path& base_dir,
                     const CaseLimits& limits, double measured_throughput);

/// The cost of a valid case's parameters; `particles` as counted by count_particles().
CaseCost estimate_cost(const params::CaseParams& params, std::int64_t particles,
                       double measured_throughput);

/// Spheres the case starts with: the species counts, the explicit list, or the particle file's
/// rows (read from disk); nullopt when the file cannot be read.
std::optional<std::int64_t> count_particles(const params::CaseParams& params);

/// The physics parts and service features of this build, lower-case words (ServerInfo).
std::vector<std::string> build_capabilities(bool tls, bool tokens);

}  // namespace hotbed::server
