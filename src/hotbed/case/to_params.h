#pragma once
// CaseSpec (protobuf) ↔ CaseParams (plain SI structs), DESIGN.md §3. The only place where the
// schema's field names meet the engine's parameters.

#include <filesystem>
#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/params/case_params.h"
#include "hotbed/v1/case.pb.h"

namespace hotbed::casefile {

/// Converts a case to engine parameters: fills the defaults of case_params.h, maps the enums,
/// checks every range and every cross-field rule of params::validate(), and returns every
/// problem at once, each named by its field path (`contact.restitution: must be in (0, 1],
/// got 1.7`). A relative particle-file path is taken from `base_dir`, the case file's folder,
/// and made absolute.
/// validate()'s warnings are not part of the result; call it for them.
Result<params::CaseParams> to_params(const v1::CaseSpec& spec,
                                     const std::filesystem::path& base_dir);

/// The conversion without the verdict: parameters with the defaults filled in, this file's
/// range problems appended to `errors` (validate() is not run). Never fails.
params::CaseParams convert_case(const v1::CaseSpec& spec, const std::filesystem::path& base_dir,
                                std::vector<FieldError>& errors);

/// The case that converts to `params`, with every field set: the inverse of to_params(), so
/// that a stored case states exactly what ran, whatever the defaults become later.
v1::CaseSpec to_spec(const params::CaseParams& params);

}  // namespace hotbed::casefile
