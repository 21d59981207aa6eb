#pragma once
// Store records ↔ service.proto messages: jobs, states and the events the service itself
// writes (the first StateChange of a job, the StateChange of a cancelled QUEUED job).

#include <cstdint>
#include <optional>
#include <string>

#include "hotbed/v1/service.pb.h"
#include "server/store/job_store.h"

namespace hotbed::server {

/// Store kind of an event holding a StateChange (other writers choose their own kinds).
inline constexpr std::string_view kServiceStateEventKind = "state";

/// The proto enum of a state, and back (nullopt for JOB_STATE_UNSPECIFIED or unknown values).
v1::JobState to_proto(JobState state);
std::optional<JobState> from_proto(v1::JobState state);

/// A stored job as a v1::Job. `full` adds case_spec (parsed back from the stored JSON);
/// `queue_position` is 1 for the next QUEUED job to start, 0 when not queued.
v1::Job to_proto(const JobRecord& record, bool full, int queue_position = 0);

/// A JobEvent holding a StateChange, timestamped now; seq is left 0 (the store numbers it).
v1::JobEvent make_state_change(v1::JobState from, v1::JobState to, const std::string& message);

/// A stored event as the message WatchJob sends: the payload parsed as a v1::JobEvent, its
/// seq the store's and its time the store's where the payload has none. nullopt when the
/// payload is not a JobEvent.
std::optional<v1::JobEvent> to_proto(const JobEvent& event);

/// Whether an event is a StateChange into a terminal state.
bool is_terminal_event(const v1::JobEvent& event);

/// Unix time [ms] now.
std::int64_t now_ms();

}  // namespace hotbed::server
