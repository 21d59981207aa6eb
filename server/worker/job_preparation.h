#pragma once
// What every executor does with a claimed job before the engine runs it (server/executor/):
// the stored case parsed and turned into parameters, written to DIR/jobs/<id>/case.json, the
// checkpoint of an earlier attempt found, and the start state (CaseSpec.start_state.job_id)
// resolved to the final checkpoint of that SUCCEEDED job. A job that fails here fails with the
// returned message, which names the field.

#include <filesystem>
#include <optional>
#include <string>

#include "hotbed/core/error.h"
#include "hotbed/params/case_params.h"
#include "server/store/job_store.h"

namespace hotbed::server {

/// File names inside a job's directory.
inline constexpr const char* kJobCheckpointName = "checkpoint.h5";
inline constexpr const char* kJobCaseName = "case.json";
inline constexpr const char* kJobLogName = "log.txt";

struct PreparedJob {
  std::filesystem::path dir;  ///< DIR/jobs/<id>/
  params::CaseParams params;
  std::string case_json;      ///< canonical, as written to case.json
  bool case_written = false;  ///< case.json holds it (a worker on another node reads it there)
  /// DIR/jobs/<id>/checkpoint.h5 when an earlier attempt left one: the run resumes from it.
  std::optional<std::filesystem::path> restart_from;
  std::optional<std::filesystem::path> start_state;  ///< a new run's start checkpoint
  std::string start_state_source;                    ///< "job <id>" when start_state is set
};

/// Prepares `job` (claimed, RUNNING) to run; `checkpoint_interval_override` replaces the
/// case's output.checkpoint_interval when set. The Error's message is the job's failure.
Result<PreparedJob> prepare_job(JobStore& store, const JobRecord& job,
                                std::optional<double> checkpoint_interval_override);

/// The final checkpoint of `owner`'s SUCCEEDED job `source`, or why there is none.
Result<std::filesystem::path> start_state_of(JobStore& store, const std::string& source,
                                             const std::string& owner);

}  // namespace hotbed::server
