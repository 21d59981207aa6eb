#include "server_commands.h"

#include <google/protobuf/util/json_util.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "hotbed/case/case_loader.h"
#include "hotbed/case/overrides.h"
#include "hotbed/case/particle_file_content.h"
#include "hotbed/case/to_params.h"
#include "hotbed/case/utf8_fields.h"
#include "hotbed/core/json_quote.h"
#include "hotbed/core/sha256.h"
#include "hotbed/stats/forecast_text.h"
#include "progress_printer.h"
#include "server/events/stream_columns.h"
#include "server_connection.h"

namespace hotbed::cli {

namespace {

namespace fs = std::filesystem;
using v1::JobState;

// The newest frame's defluidization index and forecast, at the job's present speed.
void print_defluidization(const v1::Job& job) {
  const v1::StatsFrame& f = job.newest_frame();
  if (f.has_defluidization_index())
    std::printf("  defluidization index %.2f at t = %.4g s\n", f.defluidization_index(),
                f.time_s());
  if (!f.has_defluidization_forecast_s()) return;
  const auto& p = job.progress();
  std::optional<double> speed;
  if (p.remaining_wall_seconds_estimate() > 0.0 && p.end_time_s() > p.simulated_time_s())
    speed = p.remaining_wall_seconds_estimate() / (p.end_time_s() - p.simulated_time_s());
  const stats::Forecast forecast{f.defluidization_forecast_s(), f.defluidization_forecast_low_s(),
                                 f.defluidization_forecast_high_s()};
  std::printf("  %s\n", stats::forecast_text(forecast, speed).c_str());
}

std::string to_json(const google::protobuf::Message& m) {
  std::string out;
  google::protobuf::util::JsonPrintOptions o;
  o.preserve_proto_field_names = true;
  (void)google::protobuf::util::MessageToJsonString(m, &out, o);
  return out;
}

std::string state_name(JobState s) {
  const std::string full = v1::JobState_Name(s);
  return full.rfind("JOB_STATE_", 0) == 0 ? full.substr(10) : full;
}

// A random request id, so that a retried submit returns the same job.
std::string new_request_id() {
  std::random_device device;
  std::mt19937_64 bits((static_cast<std::uint64_t>(device()) << 32) ^ device());
  char buf[40];
  std::snprintf(buf, sizeof buf, "cli-%016llx%016llx", static_cast<unsigned long long>(bits()),
                static_cast<unsigned long long>(bits()));
  return buf;
}

// The engine's statistics of a streamed frame, for the progress display.
void show_frame(ProgressPrinter& printer, const v1::StatsFrame& s) {
  stats::FrameStats f;
  server::read_stream_columns(s, f);
  sim::Progress p;
  p.step = s.progress().step();
  p.total_steps = s.progress().total_steps();
  p.time = s.progress().simulated_time_s();
  p.end_time = s.progress().end_time_s();
  p.wall_seconds = s.progress().wall_seconds();
  p.steps_this_run = s.progress().step();
  p.particle_steps_per_second = s.progress().particle_steps_per_s();
  printer.on_frame(f, p);
}

// Streams a job's events (heartbeats left out) to `on_event` until the server ends the
// stream after the terminal state; reconnects from the last seq + 1 while the server is
// briefly unavailable.
grpc::Status follow_events(const ServerOptions& options, const std::string& job_id,
                           std::uint64_t from_seq,
                           const std::function<void(const v1::JobEvent&)>& on_event) {
  auto stub = connect(options);
  std::uint64_t next = from_seq;
  grpc::Status status;
  for (int attempt = 0; attempt < 30; ++attempt) {
    grpc::ClientContext context;
    authorize(context, options);
    v1::WatchJobRequest request;
    request.set_job_id(job_id);
    request.set_from_seq(next);
    auto reader = stub->WatchJob(&context, request);
    v1::JobEvent event;
    while (reader->Read(&event)) {
      if (event.has_heartbeat()) continue;
      next = event.seq() + 1;
      on_event(event);
    }
    status = reader->Finish();
    if (status.error_code() != grpc::StatusCode::UNAVAILABLE) return status;
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  return status;
}

// Shows a job's events live until its terminal state. Returns the exit code: 0 only for
// SUCCEEDED.
int watch_job(const ServerOptions& options, const std::string& job_id, std::uint64_t from_seq) {
  ProgressPrinter printer(options.json, stdout);
  JobState final_state = v1::JOB_STATE_UNSPECIFIED;
  const grpc::Status status = follow_events(options, job_id, from_seq, [&](const v1::JobEvent& e) {
    if (e.has_state_change()) final_state = e.state_change().to_state();
    if (options.json) {
      std::printf("%s\n", to_json(e).c_str());
    } else if (e.has_stats_frame()) {
      show_frame(printer, e.stats_frame());
    } else if (e.has_state_change()) {
      printer.close();
      std::printf("%s: %s%s%s\n", job_id.c_str(), state_name(final_state).c_str(),
                  e.state_change().message().empty() ? "" : ": ",
                  e.state_change().message().c_str());
    } else if (e.has_log_line()) {
      printer.on_log(e.log_line().text());
    } else if (e.has_defluidization_alarm()) {
      printer.on_log("DEFLUIDIZATION ALARM: " + e.defluidization_alarm().message());
    }
    std::fflush(stdout);
  });
  printer.close();
  if (!status.ok()) return report_failure(status, options);
  return final_state == v1::JOB_STATE_SUCCEEDED ? 0 : 1;
}

// Follows a job's events without printing them and returns its terminal state.
JobState final_state_of(const ServerOptions& options, const std::string& job_id) {
  JobState state = v1::JOB_STATE_UNSPECIFIED;
  follow_events(options, job_id, 0, [&](const v1::JobEvent& e) {
    if (e.has_state_change()) state = e.state_change().to_state();
  });
  return state;
}

// The combinations of a sweep: every --set path=v1,v2,… contributes one of its values.
std::vector<std::vector<std::string>> sweep_combinations(const std::vector<std::string>& sets,
                                                         std::string& error) {
  std::vector<std::vector<std::string>> combos{{}};
  for (const std::string& set : sets) {
    const auto eq = set.find('=');
    if (eq == std::string::npos || eq == 0) {
      error = "--set: expected path=v1,v2,..., got '" + set + "'";
      return {};
    }
    const std::string path = set.substr(0, eq);
    std::vector<std::string> values;
    std::size_t start = eq + 1;
    while (true) {
      const auto comma = set.find(',', start);
      values.push_back(set.substr(start, comma == std::string::npos ? comma : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    std::vector<std::vector<std::string>> next;
    for (const auto& combo : combos)
      for (const auto& v : values) {
        auto extended = combo;
        extended.push_back(path + "=" + v);
        next.push_back(std::move(extended));
      }
    combos = std::move(next);
  }
  return combos;
}

// A settle-once sweep shares one settled bed: its paths must not change what settling makes.
Status check_settle_once_paths(const std::vector<std::string>& sets) {
  for (const std::string& set : sets) {
    const std::string path = set.substr(0, set.find('='));
    for (const char* made_by_settling :
         {"particles", "geometry", "settling", "seed", "start_state"})
      if (path == made_by_settling || path.rfind(std::string(made_by_settling) + ".", 0) == 0 ||
          path.rfind(std::string(made_by_settling) + "[", 0) == 0)
        return Error{"--settle-once: --set " + path +
                         " changes the settled bed that every combination shares",
                     {{path, "cannot be swept with --settle-once; sweep it without the flag"}}};
  }
  return {};
}

// --label key=value options into a label map.
Status add_labels(const std::vector<std::string>& labels,
                  google::protobuf::Map<std::string, std::string>& into) {
  for (const auto& label : labels) {
    const auto eq = label.find('=');
    if (eq == std::string::npos || eq == 0)
      return Error{"--label: expected key=value, got '" + label + "'"};
    into[label.substr(0, eq)] = label.substr(eq + 1);
  }
  return {};
}

struct CaseArgs {
  std::string case_file;
  std::vector<std::string> overrides;
};

// The case as the server takes it: overrides applied, the particle file carried along.
Result<v1::CaseSpec> load_with_overrides(const CaseArgs& args) {
  auto spec = casefile::load_case(args.case_file);
  if (!spec.ok()) return spec.error();
  if (Status s = casefile::apply_overrides(*spec, args.overrides); !s.ok()) return s.error();
  if (Status s = casefile::embed_particle_file(*spec, fs::path(args.case_file).parent_path());
      !s.ok())
    return s.error();
  // What protobuf cannot send is refused here, naming the field, not by a server that never
  // sees the request.
  if (auto bad = casefile::utf8_field_errors(*spec); !bad.empty())
    return Error{args.case_file + ": " + bad.front().field + " " + bad.front().message,
                 std::move(bad)};
  return spec;
}

int print_local_error(const Error& e, const ServerOptions& options) {
  if (options.json)
    std::printf("{\"event\":\"error\",\"message\":%s}\n",
                hotbed::json_quote(e.to_string()).c_str());
  else
    std::fprintf(stderr, "error: %s\n", e.to_string().c_str());
  return 1;
}

// Downloads one artifact into dir, resuming a partial download, and checks its SHA-256.
grpc::Status fetch_artifact(v1::SimulationService::Stub& stub, const ServerOptions& options,
                            const std::string& job_id, const std::string& name, const fs::path& dir,
                            std::string& sha256) {
  const fs::path partial = dir / (name + ".partial");
  std::int64_t offset = fs::exists(partial) ? static_cast<std::int64_t>(fs::file_size(partial)) : 0;
  grpc::ClientContext context;
  authorize(context, options);
  v1::FetchArtifactRequest request;
  request.set_job_id(job_id);
  request.set_name(name);
  request.set_offset(offset);
  auto reader = stub.FetchArtifact(&context, request);
  std::ofstream out(partial, std::ios::binary | std::ios::app);
  v1::ArtifactChunk chunk;
  while (reader->Read(&chunk)) {
    out.write(chunk.data().data(), static_cast<std::streamsize>(chunk.data().size()));
    sha256 = chunk.sha256();
  }
  out.close();
  grpc::Status status = reader->Finish();
  if (!status.ok()) return status;
  if (sha256_file(partial) != sha256) {
    fs::remove(partial);
    return grpc::Status(grpc::StatusCode::DATA_LOSS, name + ": SHA-256 mismatch, download removed");
  }
  fs::rename(partial, dir / name);
  return grpc::Status::OK;
}

}  // namespace

void add_server_commands(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ServerOptions>();
  const auto add_common = [options](CLI::App* cmd) {
    cmd->add_option("--server", options->address, "HOST:PORT of hotbed-server ($HOTBED_SERVER)");
    cmd->add_option("--token", options->token, "Bearer token ($HOTBED_TOKEN)");
    cmd->add_flag("--json", options->json, "One JSON object per line");
  };

  // submit
  auto submit_case = std::make_shared<CaseArgs>();
  auto submit_name = std::make_shared<std::string>();
  auto submit_labels = std::make_shared<std::vector<std::string>>();
  auto request_id = std::make_shared<std::string>();
  auto submit_watch = std::make_shared<bool>(false);
  CLI::App* submit = app.add_subcommand("submit", "Submit a case to the server");
  submit->add_option("case", submit_case->case_file, "Case file")
      ->required()
      ->check(CLI::ExistingFile);
  submit->add_option("--set", submit_case->overrides, "Override a field: path=value");
  submit->add_option("--name", *submit_name, "Job name (default: the case's name)");
  submit->add_option("--label", *submit_labels, "Label key=value");
  submit->add_option("--request-id", *request_id, "Idempotency key (default: random)");
  submit->add_flag("--watch", *submit_watch, "Stream the job until it ends");
  add_common(submit);
  submit->callback([=, &exit_code] {
    resolve(*options);
    auto spec = load_with_overrides(*submit_case);
    if (!spec.ok()) {
      exit_code = print_local_error(spec.error(), *options);
      return;
    }
    v1::SubmitJobRequest request;
    request.set_request_id(request_id->empty() ? new_request_id() : *request_id);
    request.set_name(*submit_name);
    if (Status s = add_labels(*submit_labels, *request.mutable_labels()); !s.ok()) {
      exit_code = print_local_error(s.error(), *options);
      return;
    }
    *request.mutable_case_spec() = *spec;
    auto stub = connect(*options);
    v1::Job job;
    const grpc::Status status =
        call(*stub, *options, &v1::SimulationService::Stub::SubmitJob, request, job);
    if (!status.ok()) {
      exit_code = report_failure(status, *options);
      return;
    }
    if (options->json) {
      job.clear_case_spec();
      std::printf("%s\n", to_json(job).c_str());
    } else {
      std::printf("%s %s\n", job.id().c_str(), state_name(job.state()).c_str());
    }
    std::fflush(stdout);
    exit_code = *submit_watch ? watch_job(*options, job.id(), 0) : 0;
  });

  // watch
  auto watch_id = std::make_shared<std::string>();
  auto from_seq = std::make_shared<std::uint64_t>(0);
  CLI::App* watch = app.add_subcommand("watch", "Stream a job's statistics until it ends");
  watch->add_option("job", *watch_id, "Job id")->required();
  watch->add_option("--from-seq", *from_seq, "First event to receive (0: the whole history)");
  add_common(watch);
  watch->callback([=, &exit_code] {
    resolve(*options);
    exit_code = watch_job(*options, *watch_id, *from_seq);
  });

  // list
  auto list_states = std::make_shared<std::vector<std::string>>();
  auto list_labels = std::make_shared<std::vector<std::string>>();
  CLI::App* list = app.add_subcommand("list", "List your jobs");
  list->add_option("--state", *list_states, "Only jobs in this state (QUEUED, RUNNING, ...)");
  list->add_option("--label", *list_labels, "Only jobs with this label key=value");
  add_common(list);
  list->callback([=, &exit_code] {
    resolve(*options);
    v1::ListJobsRequest request;
    for (const auto& s : *list_states) {
      JobState state;
      if (!v1::JobState_Parse("JOB_STATE_" + s, &state)) {
        exit_code = print_local_error(Error{"--state: unknown state '" + s + "'"}, *options);
        return;
      }
      request.add_states(state);
    }
    if (Status s = add_labels(*list_labels, *request.mutable_label_selector()); !s.ok()) {
      exit_code = print_local_error(s.error(), *options);
      return;
    }
    auto stub = connect(*options);
    do {
      v1::ListJobsResponse page;
      const grpc::Status status =
          call(*stub, *options, &v1::SimulationService::Stub::ListJobs, request, page);
      if (!status.ok()) {
        exit_code = report_failure(status, *options);
        return;
      }
      for (const auto& job : page.jobs()) {
        if (options->json) {
          std::printf("%s\n", to_json(job).c_str());
          continue;
        }
        const auto& p = job.progress();
        const double done = p.total_steps() > 0 ? 100.0 * p.step() / p.total_steps() : 0.0;
        std::printf("%-20s %-10s %5.1f%%  %s\n", job.id().c_str(), state_name(job.state()).c_str(),
                    done, job.name().c_str());
      }
      request.set_page_token(page.next_page_token());
    } while (!request.page_token().empty());
    exit_code = 0;
  });

  // status
  auto status_id = std::make_shared<std::string>();
  CLI::App* status_cmd = app.add_subcommand("status", "Show one job");
  status_cmd->add_option("job", *status_id, "Job id")->required();
  add_common(status_cmd);
  status_cmd->callback([=, &exit_code] {
    resolve(*options);
    auto stub = connect(*options);
    v1::GetJobRequest request;
    request.set_job_id(*status_id);
    request.set_view(v1::JOB_VIEW_BASIC);
    v1::Job job;
    const grpc::Status status =
        call(*stub, *options, &v1::SimulationService::Stub::GetJob, request, job);
    if (!status.ok()) {
      exit_code = report_failure(status, *options);
      return;
    }
    if (options->json) {
      std::printf("%s\n", to_json(job).c_str());
    } else {
      const auto& p = job.progress();
      std::printf("%s  %s  %s\n  step %lld of %lld, t = %.4g of %.4g s, %.3g particle-steps/s\n",
                  job.id().c_str(), state_name(job.state()).c_str(), job.name().c_str(),
                  static_cast<long long>(p.step()), static_cast<long long>(p.total_steps()),
                  p.simulated_time_s(), p.end_time_s(), p.particle_steps_per_s());
      if (job.has_placement()) {
        const auto& where = job.placement();
        std::printf("  %s job %s on %s (attempt %d)\n", where.executor().c_str(),
                    where.executor_job_id().c_str(),
                    where.node().empty() ? "no node yet" : where.node().c_str(), job.attempts());
      }
      if (job.has_newest_frame()) print_defluidization(job);
      if (!job.error_message().empty()) std::printf("  error: %s\n", job.error_message().c_str());
    }
    exit_code = 0;
  });

  // cancel
  auto cancel_id = std::make_shared<std::string>();
  CLI::App* cancel = app.add_subcommand("cancel", "Cancel a queued or running job");
  cancel->add_option("job", *cancel_id, "Job id")->required();
  add_common(cancel);
  cancel->callback([=, &exit_code] {
    resolve(*options);
    auto stub = connect(*options);
    v1::CancelJobRequest request;
    request.set_job_id(*cancel_id);
    v1::Job job;
    const grpc::Status status =
        call(*stub, *options, &v1::SimulationService::Stub::CancelJob, request, job);
    if (!status.ok()) {
      exit_code = report_failure(status, *options);
      return;
    }
    std::printf(options->json ? "{\"job_id\":\"%s\",\"state\":\"%s\"}\n" : "%s %s\n",
                job.id().c_str(), state_name(job.state()).c_str());
    exit_code = 0;
  });

  // fetch
  auto fetch_id = std::make_shared<std::string>();
  auto fetch_dir = std::make_shared<std::string>();
  CLI::App* fetch = app.add_subcommand("fetch", "Download a job's results");
  fetch->add_option("job", *fetch_id, "Job id")->required();
  fetch->add_option("-o,--output", *fetch_dir, "Directory (default: the job id)");
  add_common(fetch);
  fetch->callback([=, &exit_code] {
    resolve(*options);
    const fs::path dir = fetch_dir->empty() ? fs::path(*fetch_id) : fs::path(*fetch_dir);
    std::error_code ec;
    fs::create_directories(dir, ec);
    auto stub = connect(*options);
    exit_code = 0;
    for (const char* name :
         {"results.h5", "results.xmf", "checkpoint.h5", "case.json", "log.txt"}) {
      std::string sha;
      const grpc::Status status = fetch_artifact(*stub, *options, *fetch_id, name, dir, sha);
      const bool required = std::string(name) == "results.h5";
      if (status.ok()) {
        std::printf(options->json ? "{\"artifact\":\"%s\",\"sha256\":\"%s\"}\n" : "%s  %s\n", name,
                    sha.c_str());
      } else if (required || status.error_code() != grpc::StatusCode::NOT_FOUND) {
        exit_code = report_failure(status, *options);
        if (required) return;
      }
    }
  });

  // sweep
  auto sweep_case = std::make_shared<CaseArgs>();
  auto sweep_watch = std::make_shared<bool>(false);
  auto sweep_settle_once = std::make_shared<bool>(false);
  CLI::App* sweep =
      app.add_subcommand("sweep", "Submit one job per combination of --set path=v1,v2,... values");
  sweep->add_option("case", sweep_case->case_file, "Case file")
      ->required()
      ->check(CLI::ExistingFile);
  sweep->add_option("--set", sweep_case->overrides, "path=v1,v2,... (values without commas)")
      ->required();
  sweep->add_flag("--watch", *sweep_watch, "Wait for every job and report each final state");
  sweep->add_flag("--settle-once", *sweep_settle_once,
                  "Settle the bed in one job first and start every combination from its state");
  add_common(sweep);
  sweep->callback([=, &exit_code] {
    resolve(*options);
    std::string error;
    const auto combos = sweep_combinations(sweep_case->overrides, error);
    if (!error.empty()) {
      exit_code = print_local_error(Error{error}, *options);
      return;
    }
    if (*sweep_settle_once)
      if (Status s = check_settle_once_paths(sweep_case->overrides); !s.ok()) {
        exit_code = print_local_error(s.error(), *options);
        return;
      }
    // Every combination is checked before the first is submitted: a bad value submits nothing.
    std::vector<v1::CaseSpec> specs;
    const auto base_dir = fs::path(sweep_case->case_file).parent_path();
    std::optional<v1::CaseSpec> settle;  // --settle-once: the base case, settling only
    if (*sweep_settle_once) {
      auto spec = load_with_overrides(CaseArgs{sweep_case->case_file, {"numerics.duration_s=0"}});
      if (spec.ok()) {
        auto params = casefile::to_params(*spec, base_dir);
        if (!params.ok())
          spec = params.error();
        else if (!params->settling.enabled)
          spec = Error{"--settle-once: the case has nothing to settle",
                       {{"settling.enabled", "must be true for --settle-once, got false"}}};
      }
      if (!spec.ok()) {
        exit_code = print_local_error(spec.error(), *options);
        return;
      }
      settle = *spec;
    }
    for (auto combo : combos) {
      if (settle) {
        combo.push_back("settling.enabled=false");
        // Checked with a well-formed id; the settle job's own is set once it exists.
        combo.push_back("start_state.job_id=j-0000000000000000");
      }
      auto spec = load_with_overrides(CaseArgs{sweep_case->case_file, combo});
      if (spec.ok())
        if (auto params = casefile::to_params(*spec, base_dir); !params.ok()) spec = params.error();
      if (!spec.ok()) {
        exit_code = print_local_error(spec.error(), *options);
        return;
      }
      specs.push_back(*spec);
    }
    const std::string sweep_id = "sweep-" + new_request_id().substr(4, 12);
    auto stub = connect(*options);
    std::vector<std::pair<std::string, std::string>> jobs;  // id, combination
    // Submits one job and prints its line; false (exit_code set) when the server refused it.
    const auto submit = [&](const v1::SubmitJobRequest& request, const std::string& description) {
      v1::Job job;
      const grpc::Status status =
          call(*stub, *options, &v1::SimulationService::Stub::SubmitJob, request, job);
      if (!status.ok()) {
        exit_code = report_failure(status, *options);
        return false;
      }
      jobs.emplace_back(job.id(), description);
      std::printf(
          options->json ? "{\"sweep\":\"%s\",\"job_id\":\"%s\",\"set\":%s}\n" : "%s %s %s\n",
          sweep_id.c_str(), job.id().c_str(),
          options->json ? hotbed::json_quote(description).c_str() : description.c_str());
      return true;
    };
    std::string settle_id;
    if (settle) {
      v1::SubmitJobRequest request;
      request.set_request_id(sweep_id + "-settle");
      (*request.mutable_labels())["sweep"] = sweep_id;
      (*request.mutable_labels())["role"] = "settle";
      *request.mutable_case_spec() = *settle;
      if (!submit(request, "settling")) return;
      settle_id = jobs.back().first;
    }
    for (std::size_t c = 0; c < combos.size(); ++c) {
      const auto& combo = combos[c];
      v1::CaseSpec* spec = &specs[c];
      if (settle) spec->mutable_start_state()->set_job_id(settle_id);
      v1::SubmitJobRequest request;
      request.set_request_id(sweep_id + "-" + std::to_string(c));
      std::string description;
      (*request.mutable_labels())["sweep"] = sweep_id;
      if (settle) (*request.mutable_labels())["start_state"] = settle_id;
      for (const auto& set : combo) {
        const auto eq = set.find('=');
        (*request.mutable_labels())[set.substr(0, eq)] = set.substr(eq + 1);
        description += (description.empty() ? "" : " ") + set;
      }
      *request.mutable_case_spec() = *spec;
      if (!submit(request, description)) return;
    }
    std::fflush(stdout);
    exit_code = 0;
    if (!*sweep_watch) return;
    // One quiet watcher per job; each reports its job's end as it comes.
    std::mutex print;
    std::vector<std::thread> watchers;
    std::atomic<bool> all_succeeded{true};
    for (const auto& [id, description] : jobs)
      watchers.emplace_back([&, id = id, description = description] {
        const JobState state = final_state_of(*options, id);
        if (state != v1::JOB_STATE_SUCCEEDED) all_succeeded = false;
        std::lock_guard lock(print);
        std::printf(
            options->json ? "{\"job_id\":\"%s\",\"state\":\"%s\",\"set\":%s}\n" : "%s %s %s\n",
            id.c_str(), state_name(state).c_str(),
            options->json ? hotbed::json_quote(description).c_str() : description.c_str());
        std::fflush(stdout);
      });
    for (auto& w : watchers) w.join();
    exit_code = all_succeeded ? 0 : 1;
  });

  // validate
  auto validate_case = std::make_shared<CaseArgs>();
  CLI::App* validate = app.add_subcommand("validate", "Check a case on the server, with cost");
  validate->add_option("case", validate_case->case_file, "Case file")
      ->required()
      ->check(CLI::ExistingFile);
  validate->add_option("--set", validate_case->overrides, "Override a field: path=value");
  add_common(validate);
  validate->callback([=, &exit_code] {
    resolve(*options);
    auto spec = load_with_overrides(*validate_case);
    if (!spec.ok()) {
      exit_code = print_local_error(spec.error(), *options);
      return;
    }
    auto stub = connect(*options);
    v1::ValidateCaseRequest request;
    *request.mutable_case_spec() = *spec;
    v1::ValidateCaseResponse response;
    const grpc::Status status =
        call(*stub, *options, &v1::SimulationService::Stub::ValidateCase, request, response);
    if (!status.ok()) {
      exit_code = report_failure(status, *options);
      return;
    }
    if (options->json) {
      std::printf("%s\n", to_json(response).c_str());
    } else {
      for (const auto& v : response.violations())
        std::printf("error: %s: %s\n", v.field().c_str(), v.description().c_str());
      for (const auto& w : response.warnings())
        std::printf("warning: %s: %s\n", w.field().c_str(), w.description().c_str());
      // A case that cannot run has no cost to speak of.
      const auto& e = response.estimate();
      if (response.violations().empty() && response.has_estimate())
        std::printf(
            "%lld particles, %lld DEM steps, %.3g particle-steps, about %s at %.3g "
            "particle-steps/s%s\n",
            static_cast<long long>(e.particles()), static_cast<long long>(e.dem_steps()),
            static_cast<double>(e.particle_steps()),
            format_duration(e.wall_seconds_estimate()).c_str(), e.throughput_particle_steps_per_s(),
            (" (" + e.estimate_basis() + ")").c_str());
    }
    exit_code = response.violations().empty() ? 0 : 1;
  });
}

}  // namespace hotbed::cli
