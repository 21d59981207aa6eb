#pragma once
// The form of a server job's id, "j-" and 16 lower-case hex digits: checked by the server for
// every rpc that names a job and by the case converter for start_state.job_id.

#include <string_view>

namespace hotbed {

/// Whether `id` has the form of a job id.
inline bool is_job_id(std::string_view id) {
  if (id.size() != 18 || id.substr(0, 2) != "j-") return false;
  for (const char c : id.substr(2))
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

}  // namespace hotbed
