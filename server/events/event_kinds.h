#pragma once
// The kinds under which a job's events are stored (JobStore's JobEvent::kind), one spelling
// for every writer: the in-process workers, the service, and the reports of remote workers.

#include <string_view>

namespace hotbed::server {

/// A StatsFrame, a StateChange, a LogLine and a DefluidizationAlarm as hotbed.v1.JobEvent.
inline constexpr std::string_view kFrameEventKind = "frame";
inline constexpr std::string_view kStateEventKind = "state";
inline constexpr std::string_view kLogEventKind = "log";
inline constexpr std::string_view kAlarmEventKind = "alarm";

}  // namespace hotbed::server
