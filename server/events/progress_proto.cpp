#include "server/events/progress_proto.h"

namespace hotbed::server {

void copy_progress(const JobProgress& progress, v1::JobProgress& out) {
  out.set_step(progress.step);
  out.set_total_steps(progress.total_steps);
  out.set_simulated_time_s(progress.simulated_time_s);
  out.set_end_time_s(progress.end_time_s);
  out.set_particle_steps_per_s(progress.particle_steps_per_s);
}

JobProgress stored_progress(const v1::JobProgress& p) {
  JobProgress progress;
  progress.step = p.step();
  progress.total_steps = p.total_steps();
  progress.simulated_time_s = p.simulated_time_s();
  progress.end_time_s = p.end_time_s();
  progress.particle_steps_per_s = p.particle_steps_per_s();
  return progress;
}

}  // namespace hotbed::server
