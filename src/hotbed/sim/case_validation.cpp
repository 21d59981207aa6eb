#include "hotbed/sim/case_validation.h"

#include <string>

#include "hotbed/energy/energy_step_limits.h"
#include "hotbed/gas/gas_step_limits.h"
#include "hotbed/particles/insertion.h"

namespace hotbed::sim {

params::ValidationReport validate_case(const params::CaseParams& p) {
  params::ValidationReport report = validate_rules(p);
  check_initial_spheres(p, report);
  return report;
}

params::ValidationReport validate_rules(const params::CaseParams& p) {
  params::ValidationReport report = params::validate(p);
  if (p.gas.enabled)
    if (Status s = gas::check_time_step(p); !s.ok())
      for (const FieldError& f : s.error().fields) report.errors.push_back(f);
  if (p.gas.enabled && p.energy.enabled)
    if (Status s = energy::check_time_step(p); !s.ok())
      for (const FieldError& f : s.error().fields) report.errors.push_back(f);
  return report;
}

void check_initial_spheres(const params::CaseParams& p, params::ValidationReport& report) {
  if (!report.ok() || p.start_state.enabled()) return;
  particles::ParticleStore initial;
  if (Status s = particles::insert_particles(p, initial); !s.ok()) {
    if (s.error().fields.empty())
      report.errors.push_back({"particles", s.error().message});
    else
      for (const FieldError& f : s.error().fields) report.errors.push_back(f);
  }
}

}  // namespace hotbed::sim
