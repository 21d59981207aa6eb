#pragma once
// Cross-field checks of a case (DESIGN.md §3, step 3): the DEM time step against the collision
// time, the CFD step against the DEM step, particles against the bed, indices that must exist,
// and a few sanity limits. Fields are named by their case-file path (the proto field names,
// e.g. `numerics.dem_time_step_s`), so one report serves the CLI, the server's field
// violations and the tests alike.

#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/params/case_params.h"

namespace hotbed::params {

/// What validate() found. A case with errors must not run; warnings are worth reading.
struct ValidationReport {
  std::vector<FieldError> errors;
  std::vector<FieldError> warnings;

  bool ok() const { return errors.empty(); }
};

/// Checks the rules that span several fields; see the file comment. Never throws.
ValidationReport validate(const CaseParams& params);

/// The linear spring-dashpot collision of one contact (PHYSICS.md §2).
struct CollisionTime {
  double omega0 = 0.0;         ///< undamped angular frequency sqrt(kn / m*) [rad/s]
  double damping_ratio = 0.0;  ///< ζ = |ln e| / sqrt(π² + ln² e) [-]
  double duration = 0.0;       ///< contact time tc = π / (ω0 sqrt(1 − ζ²)) [s]
};

/// Collision numbers for stiffness `kn` [N/m], restitution `e` in (0, 1] and effective mass
/// `m_eff` [kg] (m_i m_j / (m_i + m_j) for a sphere pair, m_i against a wall).
CollisionTime collision_time(double kn, double e, double m_eff);

}  // namespace hotbed::params
