#pragma once
// Everything a case must satisfy before it runs, in one place for `hotbed run`, the server's
// ValidateCase/SubmitJob and sim::run itself: params::validate()'s rules, the CFD time step
// against the stability limits of the gas and energy solvers, and the initial spheres built as
// the run would build them (random placement that finds room; an explicit list or a particle
// file read and checked by particles/placement_check.h), so that nothing validate accepts is
// refused when the job starts.

#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/params/case_params.h"
#include "hotbed/params/validate.h"

namespace hotbed::sim {

/// params::validate(p), plus the gas and energy time-step limits and the initial spheres as
/// errors: validate_rules() then check_initial_spheres().
params::ValidationReport validate_case(const params::CaseParams& p);

/// params::validate(p) and the time-step limits: everything but building the spheres.
params::ValidationReport validate_rules(const params::CaseParams& p);

/// Builds the initial spheres as the run would and adds what refuses them to `report`; only
/// once the rest holds (a case with a start state takes them from there, so its insertion is
/// not built). A server calls it after its limits, so that it never builds 10⁹ spheres.
void check_initial_spheres(const params::CaseParams& p, params::ValidationReport& report);

}  // namespace hotbed::sim
