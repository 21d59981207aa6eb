#pragma once
// A job's change of state as the store and its watchers see it: the transition in the store,
// then its StateChange event stored and published on the StreamHub, whose stream for the job
// closes when the new state is terminal. For the writers outside the in-process workers: the
// Slurm executor and the service that takes remote workers' reports.

#include <chrono>
#include <optional>
#include <string>

#include "server/queue/job_state.h"
#include "server/store/job_store.h"
#include "server/stream/stream_hub.h"

namespace hotbed::server {

/// How long a job may read terminal in the store without its terminal StateChange stored
/// before a stream of its events ends anyway (the writer stores the transition, then the
/// event; the hub closes the job once the event is published, which ends a stream at once).
inline constexpr auto kTerminalEventGrace = std::chrono::milliseconds(1000);

/// Stores and publishes the StateChange event `from` → `to` (nothing else).
void record_state_event(JobStore& store, StreamHub& hub, const std::string& id,
                        std::optional<JobState> from, JobState to, const std::string& message);

/// JobStore::transition, then its event; the store's error (and no event) when refused.
StoreResult<JobRecord> record_transition(JobStore& store, StreamHub& hub, const std::string& id,
                                         JobState from, JobState to, const std::string& message);

/// JobStore::requeue (RUNNING → QUEUED), then its event.
StoreResult<JobRecord> record_requeue(JobStore& store, StreamHub& hub, const std::string& id,
                                      const std::string& message);

}  // namespace hotbed::server
