#include "server/events/newest_frame.h"

#include <algorithm>

#include "server/events/event_kinds.h"

namespace hotbed::server {

std::optional<v1::StatsFrame> newest_frame(const StreamHub& hub, const std::string& job_id,
                                           int look_back) {
  const std::int64_t latest = hub.latest(job_id);
  if (latest <= 0) return std::nullopt;
  // The hub's recent events may begin later than the look-back (a job's first events, stored
  // at submission, were never among them): look back as far as they reach.
  std::optional<std::vector<JobEvent>> recent;
  for (std::int64_t from = std::max<std::int64_t>(1, latest - look_back + 1);
       !recent && from <= latest; ++from)
    recent = hub.recent(job_id, from, look_back);
  if (!recent) return std::nullopt;
  for (auto it = recent->rbegin(); it != recent->rend(); ++it) {
    v1::JobEvent event;
    if (it->kind == kFrameEventKind && event.ParseFromString(it->payload) &&
        event.has_stats_frame())
      return event.stats_frame();
  }
  return std::nullopt;
}

}  // namespace hotbed::server
