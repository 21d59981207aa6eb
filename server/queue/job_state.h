#pragma once
// The job state machine of DESIGN.md §5: QUEUED → RUNNING → SUCCEEDED | FAILED | CANCELLED,
// and QUEUED → CANCELLED. States are spelled as the proto spells them, so the store, the
// CLI's --json output and the service agree on one name per state.

#include <array>
#include <optional>
#include <string_view>

namespace hotbed::server {

enum class JobState { kQueued, kRunning, kSucceeded, kFailed, kCancelled };

/// Every state, in the order of the enum (for counts and tests).
inline constexpr std::array<JobState, 5> kAllJobStates = {JobState::kQueued, JobState::kRunning,
                                                          JobState::kSucceeded, JobState::kFailed,
                                                          JobState::kCancelled};

/// The proto spelling: "QUEUED", "RUNNING", "SUCCEEDED", "FAILED", "CANCELLED".
constexpr std::string_view job_state_name(JobState s) {
  switch (s) {
    case JobState::kQueued:
      return "QUEUED";
    case JobState::kRunning:
      return "RUNNING";
    case JobState::kSucceeded:
      return "SUCCEEDED";
    case JobState::kFailed:
      return "FAILED";
    case JobState::kCancelled:
      return "CANCELLED";
  }
  return "UNKNOWN";
}

/// The state a proto spelling names; nullopt for anything else (case-sensitive).
constexpr std::optional<JobState> parse_job_state(std::string_view name) {
  for (const JobState s : kAllJobStates) {
    if (job_state_name(s) == name) return s;
  }
  return std::nullopt;
}

/// True for the states a job never leaves.
constexpr bool is_terminal(JobState s) {
  return s == JobState::kSucceeded || s == JobState::kFailed || s == JobState::kCancelled;
}

/// Whether a job may go from `from` to `to` in normal operation. RUNNING → QUEUED is not among
/// them: only crash recovery (JobStore::requeue_running at startup) puts a job back in the queue.
constexpr bool allowed(JobState from, JobState to) {
  switch (from) {
    case JobState::kQueued:
      return to == JobState::kRunning || to == JobState::kCancelled;
    case JobState::kRunning:
      return is_terminal(to);
    default:
      return false;
  }
}

}  // namespace hotbed::server
