#include "hotbed/sim/case_validation.h"

#include <string>

#include "hotbed/gas/gas_step_limits.h"

namespace hotbed::sim {

std::vector<FieldError> unavailable_parts(const params::CaseParams& p) {
  std::vector<FieldError> missing;
  const auto refuse = [&](bool on, const char* field, const char* what) {
    if (on)
      missing.push_back({field, std::string(what) +
                                    " is not available in this build of hotbed yet; got true, "
                                    "set it to false"});
  };
  refuse(p.energy.enabled, "energy.enabled", "heat transfer");
  refuse(p.bridges.enabled, "bridges.enabled", "the solid-bridge model");
  return missing;
}

params::ValidationReport validate_case(const params::CaseParams& p) {
  params::ValidationReport report = params::validate(p);
  if (p.gas.enabled)
    if (Status s = gas::check_time_step(p); !s.ok())
      for (const FieldError& f : s.error().fields) report.errors.push_back(f);
  for (FieldError& f : unavailable_parts(p)) report.errors.push_back(std::move(f));
  return report;
}

}  // namespace hotbed::sim
