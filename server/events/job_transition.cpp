#include "server/events/job_transition.h"

#include "server/events/event_kinds.h"
#include "server/events/job_state_proto.h"

namespace hotbed::server {

void record_state_event(JobStore& store, StreamHub& hub, const std::string& id,
                        std::optional<JobState> from, JobState to, const std::string& message) {
  const v1::JobEvent event = make_state_change(to_proto(from), to_proto(to), message);
  auto seq = store.append_event(id, std::string(kStateEventKind), event.SerializeAsString());
  if (seq) hub.publish(id, *seq);
  if (is_terminal(to)) hub.close(id);
}

StoreResult<JobRecord> record_transition(JobStore& store, StreamHub& hub, const std::string& id,
                                         JobState from, JobState to, const std::string& message) {
  auto record = store.transition(id, from, to, message);
  if (record) record_state_event(store, hub, id, from, to, message);
  return record;
}

StoreResult<JobRecord> record_requeue(JobStore& store, StreamHub& hub, const std::string& id,
                                      const std::string& message) {
  auto record = store.requeue(id, message);
  if (record) record_state_event(store, hub, id, JobState::kRunning, JobState::kQueued, message);
  return record;
}

}  // namespace hotbed::server
