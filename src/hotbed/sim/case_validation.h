#pragma once
// Everything a case must satisfy before it runs, in one place for `hotbed run`, the server's
// ValidateCase/SubmitJob and sim::run itself: params::validate()'s rules and the CFD time step
// against the stability limits of the gas and energy solvers.

#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/params/case_params.h"
#include "hotbed/params/validate.h"

namespace hotbed::sim {

/// params::validate(p), plus the gas and energy time-step limits as errors.
params::ValidationReport validate_case(const params::CaseParams& p);

}  // namespace hotbed::sim
