#include "server/worker/job_events.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "server/events/stream_columns.h"

namespace hotbed::server {

namespace {

// Sets `event`'s time stamp to now (UTC).
void stamp_now(v1::JobEvent& event) {
  const auto since_epoch = std::chrono::system_clock::now().time_since_epoch();
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(since_epoch);
  const auto nanos = std::chrono::duration_cast<std::chrono::nanoseconds>(since_epoch - seconds);
  event.mutable_time()->set_seconds(seconds.count());
  event.mutable_time()->set_nanos(static_cast<std::int32_t>(nanos.count()));
}

void copy_histogram(const stats::Histogram& from, v1::Histogram* to) {
  to->mutable_bin_edges()->Add(from.edges.begin(), from.edges.end());
  to->mutable_counts()->Add(from.counts.begin(), from.counts.end());
}

void copy_profiles(const stats::VerticalProfiles& from, v1::VerticalProfiles* to) {
  to->mutable_z_m()->Add(from.z.begin(), from.z.end());
  to->mutable_voidage()->Add(from.voidage.begin(), from.voidage.end());
  to->mutable_gas_temperature_k()->Add(from.gas_temperature.begin(), from.gas_temperature.end());
  to->mutable_particle_temperature_k()->Add(from.particle_temperature.begin(),
                                            from.particle_temperature.end());
}

}  // namespace

v1::JobProgress progress_message(const sim::Progress& progress, double earlier_wall_seconds) {
  v1::JobProgress m;
  m.set_step(progress.step);
  m.set_total_steps(progress.total_steps);
  m.set_simulated_time_s(progress.time);
  m.set_end_time_s(progress.end_time);
  m.set_particle_steps_per_s(progress.particle_steps_per_second);
  m.set_wall_seconds(earlier_wall_seconds + progress.wall_seconds);
  if (progress.steps_this_run > 0 && progress.wall_seconds > 0.0) {
    const double steps_per_second =
        static_cast<double>(progress.steps_this_run) / progress.wall_seconds;
    const auto left =
        static_cast<double>(std::max<std::int64_t>(0, progress.total_steps - progress.step));
    m.set_remaining_wall_seconds_estimate(left / steps_per_second);
  }
  return m;
}

v1::JobEvent frame_event(const stats::FrameStats& frame, const v1::JobProgress& progress) {
  v1::JobEvent event;
  stamp_now(event);
  v1::StatsFrame* f = event.mutable_stats_frame();
  f->set_phase(frame.phase == 0 ? v1::RUN_PHASE_SETTLING : v1::RUN_PHASE_MAIN);
  set_stream_columns(frame, *f);
  copy_histogram(frame.agglomerate_size, f->mutable_agglomerate_size());
  if (!frame.agglomerate_mass.edges.empty())
    copy_histogram(frame.agglomerate_mass, f->mutable_agglomerate_mass());
  if (!frame.contact_time.edges.empty())
    copy_histogram(frame.contact_time, f->mutable_contact_time());
  if (frame.cohesion_force) copy_histogram(*frame.cohesion_force, f->mutable_cohesion_force());
  if (frame.repulsion_force) copy_histogram(*frame.repulsion_force, f->mutable_repulsion_force());
  if (frame.profiles) copy_profiles(*frame.profiles, f->mutable_profiles());
  *f->mutable_progress() = progress;
  return event;
}

v1::JobEvent state_event(std::optional<JobState> from, JobState to, const std::string& message) {
  return make_state_change(to_proto(from), to_proto(to), message);
}

v1::JobEvent alarm_event(const sim::Alarm& alarm) {
  v1::JobEvent event;
  stamp_now(event);
  v1::DefluidizationAlarm* a = event.mutable_defluidization_alarm();
  a->set_index(alarm.index);
  a->set_threshold(alarm.threshold);
  a->set_message(alarm.message);
  a->set_simulated_time_s(alarm.time);
  return event;
}

v1::JobEvent log_event(v1::LogLevel level, std::string_view text) {
  v1::JobEvent event;
  stamp_now(event);
  event.mutable_log_line()->set_level(level);
  event.mutable_log_line()->set_text(std::string(text));
  return event;
}

std::string run_end_text(const sim::RunSummary& summary) {
  char time[32];
  std::snprintf(time, sizeof time, "%.6g", summary.time);
  return "t = " + std::string(time) + " s after " + std::to_string(summary.steps) + " steps";
}

v1::LogLevel log_level_of(std::string_view line) {
  if (line.starts_with("warning:")) return v1::LOG_LEVEL_WARNING;
  if (line.starts_with("error:")) return v1::LOG_LEVEL_ERROR;
  return v1::LOG_LEVEL_INFO;
}

}  // namespace hotbed::server
