#pragma once
// The events a worker records for its job (DESIGN.md §5, WatchJob): each one a hotbed.v1.JobEvent,
// serialized into the JobStore's numbered events under one of the kinds below. The seq inside a
// stored payload is 0: the store numbers events as it appends them, and the service sets the
// JobEvent's seq from the stored event when it sends it.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hotbed/sim/run.h"
#include "hotbed/stats/frame_stats.h"
#include "hotbed/v1/service.pb.h"
#include "server/events/event_kinds.h"
#include "server/events/job_state_proto.h"
#include "server/queue/job_state.h"

namespace hotbed::server {

/// The JobProgress of a run: `progress` as sim::run reports it, plus `earlier_wall_seconds` [s]
/// spent by the job's earlier runs (before a restart). The remaining wall time is estimated from
/// this run's steps per wall-clock second (0 while unknown).
v1::JobProgress progress_message(const sim::Progress& progress, double earlier_wall_seconds);

/// One stats frame as a JobEvent: the fields FrameStats knows (the gas fields and profiles when
/// the case has gas, ΔP from when the gas flows; the bridge count and force histograms when it
/// has bridges), the size, mass and contact-time histograms, the progress. The time stamp is
/// now.
v1::JobEvent frame_event(const stats::FrameStats& frame, const v1::JobProgress& progress);

/// A state change as a JobEvent (`from` nullopt for a job's first event); time stamp now.
v1::JobEvent state_event(std::optional<JobState> from, JobState to, const std::string& message);

/// A defluidization alarm as a JobEvent; time stamp now.
v1::JobEvent alarm_event(const sim::Alarm& alarm);

/// A log line as a JobEvent; time stamp now.
v1::JobEvent log_event(v1::LogLevel level, std::string_view text);

/// Where a run ended, for the messages of its outcome: "t = 0.45 s after 450000 steps".
std::string run_end_text(const sim::RunSummary& summary);

/// The level a line of the engine's log has: WARNING for "warning: …", ERROR for "error: …",
/// INFO otherwise.
v1::LogLevel log_level_of(std::string_view line);

}  // namespace hotbed::server
