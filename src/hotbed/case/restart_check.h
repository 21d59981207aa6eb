#pragma once
// Whether a run may go on from a checkpoint with the case it is given now (`hotbed run
// --restart`). The checkpoint continues one run bit for bit, so the case must be the one it
// was written with, except for what a restart is for: a later end (numerics.duration_s), other
// outputs (output.*) and the name. And it must come from this version of hotbed, whose engine
// wrote it.

#include <string>
#include <string_view>
#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/v1/case.pb.h"

namespace hotbed::casefile {

/// Fields a restart may change.
inline constexpr std::string_view kRestartMayChange[] = {"name", "numerics.duration_s", "output"};

/// Every difference between the case `now` and the case JSON stored in the checkpoint, each a
/// FieldError naming the field with both values; a stored case that does not parse is one
/// error on "restart". Empty: the restart continues the same run.
std::vector<FieldError> restart_case_differences(const v1::CaseSpec& now,
                                                 std::string_view checkpoint_case_json,
                                                 const std::string& checkpoint);

}  // namespace hotbed::casefile
