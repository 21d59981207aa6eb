#pragma once
// Job states between the store's enum and service.proto, and the StateChange event that records
// a transition: one spelling for the service (which writes a job's first and its cancel events)
// and the workers (which write the rest).

#include <optional>
#include <string>

#include "hotbed/v1/service.pb.h"
#include "server/queue/job_state.h"

namespace hotbed::server {

/// The proto enum of a state; nullopt → JOB_STATE_UNSPECIFIED (a job's first event has no
/// `from`).
v1::JobState to_proto(std::optional<JobState> state);
/// Back from the proto enum; nullopt for JOB_STATE_UNSPECIFIED or unknown values.
std::optional<JobState> from_proto(v1::JobState state);

/// A JobEvent holding a StateChange, timestamped now; seq is left 0 (the store numbers it).
v1::JobEvent make_state_change(v1::JobState from, v1::JobState to, const std::string& message);

}  // namespace hotbed::server
