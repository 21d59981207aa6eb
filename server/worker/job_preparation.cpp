#include "server/worker/job_preparation.h"

#include <fstream>
#include <system_error>

#include "hotbed/case/case_json.h"
#include "hotbed/case/case_loader.h"
#include "hotbed/case/to_params.h"

namespace hotbed::server {

namespace {

namespace fs = std::filesystem;

// Writes `text` to `file` whole; false on any failure.
bool write_file(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  return static_cast<bool>(out);
}

}  // namespace

Result<fs::path> start_state_of(JobStore& store, const std::string& source,
                                const std::string& owner) {
  auto record = store.get(owner, source);
  if (!record.ok())
    return Error{"start_state.job_id: job " + source + " is gone (" + record.error().to_string() +
                 "), so this job has no start state"};
  if (record->state != JobState::kSucceeded)
    return Error{"start_state.job_id: job " + source + " ended " +
                 std::string(job_state_name(record->state)) +
                 (record->error.empty() ? std::string() : " (" + record->error + ")") +
                 ", so it left no final state to start from"};
  auto dir = store.job_dir(source);
  if (!dir.ok()) return Error{"start_state.job_id: " + dir.error().to_string()};
  std::error_code ec;
  const fs::path checkpoint = *dir / kJobCheckpointName;
  if (!fs::exists(checkpoint, ec))
    return Error{"start_state.job_id: job " + source + " has no " + checkpoint.string()};
  return checkpoint;
}

Result<PreparedJob> prepare_job(JobStore& store, const JobRecord& job,
                                std::optional<double> checkpoint_interval_override) {
  auto dir = store.job_dir(job.id);
  if (!dir.ok()) return Error{"the job directory is not available: " + dir.error().to_string()};
  PreparedJob prepared;
  prepared.dir = *dir;
  // A case that cannot be read is still written out, for whoever looks into the failure.
  auto spec = casefile::parse_case(job.case_json, casefile::CaseFormat::kJson, "case_json");
  if (!spec.ok()) {
    write_file(*dir / kJobCaseName, job.case_json);
    return Error{spec.error().to_string()};
  }
  auto params = casefile::to_params(*spec, *dir);
  if (!params.ok()) {
    write_file(*dir / kJobCaseName, job.case_json);
    return Error{params.error().to_string()};
  }
  prepared.params = std::move(*params);
  if (checkpoint_interval_override)
    prepared.params.output.checkpoint_interval = *checkpoint_interval_override;
  prepared.case_json = casefile::case_to_json(*spec);
  prepared.case_written = write_file(*dir / kJobCaseName, prepared.case_json);

  std::error_code ec;
  const fs::path checkpoint = *dir / kJobCheckpointName;
  if (fs::exists(checkpoint, ec)) {
    prepared.restart_from = checkpoint;
  } else if (!prepared.params.start_state.job_id.empty()) {
    auto from = start_state_of(store, prepared.params.start_state.job_id, job.owner);
    if (!from.ok()) return Error{from.error().message};
    prepared.start_state = *from;
    prepared.start_state_source = "job " + prepared.params.start_state.job_id;
  }
  return prepared;
}

}  // namespace hotbed::server
