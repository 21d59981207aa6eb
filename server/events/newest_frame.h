#pragma once
// The newest stats frame of a job that the StreamHub still holds among its recent events: what
// a dashboard's job list and the metrics show of a running job without reading the store.

#include <optional>
#include <string>

#include "hotbed/v1/service.pb.h"
#include "server/stream/stream_hub.h"

namespace hotbed::server {

/// Looks back through the job's newest `look_back` events; nullopt when none is a frame.
std::optional<v1::StatsFrame> newest_frame(const StreamHub& hub, const std::string& job_id,
                                           int look_back = 16);

}  // namespace hotbed::server
