#include "hotbed/sim/case_validation.h"

#include <string>

#include "hotbed/energy/energy_step_limits.h"
#include "hotbed/gas/gas_step_limits.h"

namespace hotbed::sim {

params::ValidationReport validate_case(const params::CaseParams& p) {
  params::ValidationReport report = params::validate(p);
  if (p.gas.enabled)
    if (Status s = gas::check_time_step(p); !s.ok())
      for (const FieldError& f : s.error().fields) report.errors.push_back(f);
  if (p.gas.enabled && p.energy.enabled)
    if (Status s = energy::check_time_step(p); !s.ok())
      for (const FieldError& f : s.error().fields) report.errors.push_back(f);
  return report;
}

}  // namespace hotbed::sim
