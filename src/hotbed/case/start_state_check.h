#pragma once
// Whether a case may start from the state of an earlier run (CaseSpec.start_state): the state
// carries particle positions, sizes and masses, bodies and contact history made on one bed, so
// the new case must describe that bed. Checked: the particle count, the geometry (box and
// walls) and the materials (their number and densities, which the stored masses were made
// with). Everything else (sintering properties, gas, bridges, durations) may differ.

#include <string>
#include <string_view>
#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/params/case_params.h"

namespace hotbed::casefile {

/// Every mismatch between `next` and the case `source` that made the state, each naming the
/// field of `next` and both values; `source_name` says where the state came from in messages
/// (e.g. "job j-…" or a checkpoint path). Empty: compatible.
std::vector<FieldError> check_start_state(const params::CaseParams& next,
                                          const params::CaseParams& source,
                                          const std::string& source_name);

/// The same check against the case JSON stored with the state (a checkpoint's case_json
/// attribute, a job's case); a source that does not parse is one error on `start_state`.
std::vector<FieldError> check_start_state(const params::CaseParams& next,
                                          std::string_view source_case_json,
                                          const std::string& source_name);

}  // namespace hotbed::casefile
