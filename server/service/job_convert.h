#pragma once
// Store records ↔ service.proto messages: jobs and stored events (states and StateChange
// events: server/events/job_state_proto.h).

#include <cstdint>
#include <optional>
#include <string>

#include "hotbed/v1/service.pb.h"
#include "server/events/event_kinds.h"
#include "server/events/job_state_proto.h"
#include "server/events/progress_proto.h"
#include "server/store/job_store.h"

namespace hotbed::server {

/// A stored job as a v1::Job. `full` adds case_spec (parsed back from the stored JSON);
/// `queue_position` is 1 for the next QUEUED job to start, 0 when not queued.
v1::Job to_proto(const JobRecord& record, bool full, int queue_position = 0);

/// A stored event as the message WatchJob sends: the payload parsed as a v1::JobEvent, its
/// seq the store's and its time the store's where the payload has none. nullopt when the
/// payload is not a JobEvent.
std::optional<v1::JobEvent> to_proto(const JobEvent& event);

/// Whether an event is a StateChange into a terminal state.
bool is_terminal_event(const v1::JobEvent& event);

/// Unix time [ms] now.
std::int64_t now_ms();

}  // namespace hotbed::server
