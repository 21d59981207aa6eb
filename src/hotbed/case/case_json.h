#pragma once
// The case as JSON for storing beside its results (the `case_json` attribute of results.h5,
// DESIGN.md §4, and the case.json artifact).

#include <string>

#include "hotbed/v1/case.pb.h"

namespace hotbed::casefile {

/// The whole case as pretty JSON with the original field names and every field present, the
/// defaults filled in, so that it states exactly what ran even if the defaults change later.
/// Meant for a case that passed to_params(); parse_case() reads it back.
std::string case_to_json(const v1::CaseSpec& spec);

}  // namespace hotbed::casefile
