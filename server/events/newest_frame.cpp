#include "server/events/newest_frame.h"

#include "server/events/event_kinds.h"

namespace hotbed::server {

std::optional<v1::StatsFrame> newest_frame(const StreamHub& hub, const std::string& job_id,
                                           int look_back) {
  const std::vector<JobEvent> recent = hub.newest(job_id, look_back);
  for (auto it = recent.rbegin(); it != recent.rend(); ++it) {
    v1::JobEvent event;
    if (it->kind == kFrameEventKind && event.ParseFromString(it->payload) &&
        event.has_stats_frame())
      return event.stats_frame();
  }
  return std::nullopt;
}

}  // namespace hotbed::server
