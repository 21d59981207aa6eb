#pragma once
// sim::run(): the whole time loop of one case (DESIGN.md §2). It never prints, never exits the
// process and reports failures as values; the CLI's `hotbed run` and the server's workers
// call it alike. Progress and statistics reach the caller through an Observer.

#include <cstdint>
#include <filesystem>
#include <stop_token>
#include <string>

#include "hotbed/core/error.h"
#include "hotbed/params/case_params.h"
#include "hotbed/sim/bed_picture.h"
#include "hotbed/stats/frame_stats.h"

namespace hotbed::sim {

struct RunOptions {
  std::filesystem::path output_dir;    ///< results.h5, results.xmf, checkpoint.h5 go here
  int threads = 0;                     ///< 0: every core
  std::filesystem::path restart_from;  ///< a checkpoint.h5 to continue from; empty: fresh
  std::string case_json;               ///< the case as given, stored in the results
  /// The checkpoint.h5 of params.start_state.job_id, resolved by the server that ran that job;
  /// a case with start_state.checkpoint_path needs none. Ignored when restarting.
  std::filesystem::path start_state;
  /// Where the start state came from, for the record (e.g. "job j-…"); empty: its path.
  std::string start_state_source;
};

/// Where a run stands, reported after every stats frame.
struct Progress {
  std::int64_t step = 0;
  std::int64_t total_steps = 0;
  double time = 0.0;                       ///< [s]
  double end_time = 0.0;                   ///< [s]
  double wall_seconds = 0.0;               ///< since this run (or restart) began
  std::int64_t steps_this_run = 0;         ///< steps done since this run (or restart) began
  double particle_steps_per_second = 0.0;  ///< measured throughput of this run
};

/// The defluidization index rose through its alarm threshold (stats/defluidization.h).
struct Alarm {
  double index = 0.0;      ///< [-], 0 … 1
  double threshold = 0.0;  ///< [-]
  double time = 0.0;       ///< simulated time of the frame that raised it [s]
  std::int64_t step = 0;   ///< and its DEM step
  std::string message;     ///< the indicators, for people
};

/// Receives what a run reports. Called on the thread that runs the case; keep it quick.
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on_frame(const stats::FrameStats& /*frame*/, const Progress& /*progress*/) {}
  virtual void on_log(const std::string& /*line*/) {}
  virtual void on_alarm(const Alarm& /*alarm*/) {}
  /// After each snapshot is written: the spheres as a picture of the bed shows them.
  virtual void on_snapshot(const BedPicture& /*picture*/) {}
};

enum class RunStatus { kCompleted, kStopped };

struct RunSummary {
  RunStatus status = RunStatus::kCompleted;
  std::int64_t steps = 0;  ///< DEM steps at the end
  double time = 0.0;       ///< simulated time at the end [s]
  double wall_seconds = 0.0;
  std::int64_t particle_steps = 0;  ///< particles × steps done by this call
  double gas_seconds = 0.0;         ///< of wall_seconds, in the gas solve
  double coupling_seconds = 0.0;    ///< of wall_seconds, in the coupling (voidage, drag)
  double heat_seconds = 0.0;    ///< of wall_seconds, in the gas energy solve and the heat exchange
  double output_seconds = 0.0;  ///< of wall_seconds, in statistics, snapshots and checkpoints
};

/// Runs a validated case to its end, or until `stop` is requested (then it checkpoints and
/// returns kStopped). With params.start_state it begins from that earlier run's state at
/// t = 0 (results.h5 records the source in its root attribute start_state). With
/// options.restart_from it continues a checkpointed run, and the results equal those of the
/// uninterrupted run bit for bit for the same thread count.
Result<RunSummary> run(const params::CaseParams& params, const RunOptions& options,
                       Observer& observer, std::stop_token stop = {});

/// Threads a run will use for options.threads (0 → every core).
int resolve_threads(int requested);

}  // namespace hotbed::sim
