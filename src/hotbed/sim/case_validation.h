#pragma once
// Everything a case must satisfy before it runs, in one place for `hotbed run`, the server's
// ValidateCase/SubmitJob and sim::run itself: params::validate()'s rules, the gas time step
// against the gas solver's stability limits, and the parts this build has.

#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/params/case_params.h"
#include "hotbed/params/validate.h"

namespace hotbed::sim {

/// The parts the case switches on that this build of the engine does not have, each named by
/// its field (e.g. `energy.enabled`).
std::vector<FieldError> unavailable_parts(const params::CaseParams& p);

/// params::validate(p), plus the gas time-step limits and unavailable_parts() as errors.
params::ValidationReport validate_case(const params::CaseParams& p);

}  // namespace hotbed::sim
