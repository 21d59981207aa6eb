#include "run_command.h"

#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#include "hotbed/case/case_json.h"
#include "hotbed/case/case_loader.h"
#include "hotbed/case/overrides.h"
#include "hotbed/case/restart_check.h"
#include "hotbed/case/start_state_check.h"
#include "hotbed/case/to_params.h"
#include "hotbed/core/json_quote.h"
#include "hotbed/sim/checkpoint.h"
#include "hotbed/sim/run.h"
#include "progress_printer.h"

namespace hotbed::cli {

namespace {

struct RunArgs {
  std::string case_file;
  std::string output_dir;
  std::vector<std::string> overrides;
  int threads = 0;
  std::string restart;
  bool json = false;
};

// Turns SIGINT/SIGTERM into a stop request: the run checkpoints and ends cleanly. Signals are
// taken by a dedicated thread with sigwait, so nothing runs inside a signal handler.
class StopOnSignal {
 public:
  StopOnSignal() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGINT);
    sigaddset(&set_, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set_, nullptr);
    waiter_ = std::thread([this] {
      int signal = 0;
      sigwait(&set_, &signal);
      if (!done_) source_.request_stop();
    });
  }
  ~StopOnSignal() {
    done_ = true;
    pthread_kill(waiter_.native_handle(), SIGTERM);  // wakes the waiter
    waiter_.join();
    pthread_sigmask(SIG_UNBLOCK, &set_, nullptr);
  }
  std::stop_token token() const { return source_.get_token(); }
  bool stopped() const { return source_.stop_requested(); }

 private:
  sigset_t set_;
  std::stop_source source_;
  std::atomic<bool> done_{false};
  std::thread waiter_;
};

void print_error(const Error& e, bool json) {
  if (!json) {
    std::fprintf(stderr, "error: %s\n", e.to_string().c_str());
    return;
  }
  std::string fields;
  for (const FieldError& f : e.fields) {
    if (!fields.empty()) fields += ",";
    fields += "{\"field\":" + hotbed::json_quote(f.field) +
              ",\"message\":" + hotbed::json_quote(f.message) + "}";
  }
  std::printf("{\"event\":\"error\",\"message\":%s,\"fields\":[%s]}\n",
              hotbed::json_quote(e.message).c_str(), fields.c_str());
}

// A restart continues the checkpoint's own run: the same version, the same case but for what
// a restart may change (casefile/restart_check.h).
Status check_restart(const v1::CaseSpec& spec, const std::string& checkpoint) {
  auto version = sim::checkpoint_version(checkpoint);
  auto stored = sim::checkpoint_case_json(checkpoint);
  if (!version.ok()) return Error{"--restart: " + version.error().message};
  if (!stored.ok()) return Error{"--restart: " + stored.error().message};
  if (*version != HOTBED_VERSION)
    return Error{"--restart: " + checkpoint + " was written by hotbed " + *version +
                     ", this is hotbed " + HOTBED_VERSION +
                     "; a checkpoint continues only the engine that wrote it (run the case "
                     "from its start, or with hotbed " +
                     *version + ")",
                 {{"restart", "written by hotbed " + *version}}};
  std::vector<FieldError> differences =
      casefile::restart_case_differences(spec, *stored, checkpoint);
  if (differences.empty()) return {};
  const std::size_t n = differences.size();
  return Error{"--restart: the case differs from the run " + checkpoint + " continues in " +
                   std::to_string(n) + (n == 1 ? " field" : " fields") +
                   " (a restart may change only numerics.duration_s, output.* and name)",
               std::move(differences)};
}

int run_case(const RunArgs& args) {
  auto spec = casefile::load_case(args.case_file);
  if (!spec.ok()) {
    print_error(spec.error(), args.json);
    return 1;
  }
  if (Status s = casefile::apply_overrides(*spec, args.overrides); !s.ok()) {
    print_error(s.error(), args.json);
    return 1;
  }
  const auto base_dir = std::filesystem::path(args.case_file).parent_path();
  auto params = casefile::to_params(*spec, base_dir);
  if (!params.ok()) {
    print_error(params.error(), args.json);
    return 1;
  }
  if (!args.restart.empty()) {
    if (Status s = check_restart(*spec, args.restart); !s.ok()) {
      print_error(s.error(), args.json);
      return 1;
    }
  }
  if (args.restart.empty() && !params->start_state.checkpoint_path.empty()) {
    const std::string& from = params->start_state.checkpoint_path;
    auto source = sim::checkpoint_case_json(from);
    if (!source.ok()) {
      print_error(Error{"start_state.checkpoint_path: " + source.error().message,
                        {{"start_state.checkpoint_path", "no readable checkpoint at " + from}}},
                  args.json);
      return 1;
    }
    const auto problems = casefile::check_start_state(*params, *source, from);
    if (!problems.empty()) {
      print_error(Error{"the case does not fit its start state", problems}, args.json);
      return 1;
    }
  }
  sim::RunOptions options;
  options.output_dir = args.output_dir;
  options.threads = args.threads;
  options.restart_from = args.restart;
  options.case_json = casefile::case_to_json(*spec);

  ProgressPrinter printer(args.json, stdout);
  StopOnSignal stop;
  auto summary = sim::run(*params, options, printer, stop.token());
  printer.close();
  if (!summary.ok()) {
    print_error(summary.error(), args.json);
    return 1;
  }
  const bool completed = summary->status == sim::RunStatus::kCompleted;
  const double rate =
      summary->wall_seconds > 0 ? summary->particle_steps / summary->wall_seconds : 0.0;
  if (args.json) {
    std::printf(
        "{\"event\":\"done\",\"state\":\"%s\",\"time_s\":%.6g,\"steps\":%lld,"
        "\"wall_seconds\":%.3f,\"gas_seconds\":%.3f,\"coupling_seconds\":%.3f,"
        "\"heat_seconds\":%.3f,\"output_seconds\":%.3f,"
        "\"particle_steps_per_s\":%.4g,\"output\":%s}\n",
        completed ? "SUCCEEDED" : "INTERRUPTED", summary->time,
        static_cast<long long>(summary->steps), summary->wall_seconds, summary->gas_seconds,
        summary->coupling_seconds, summary->heat_seconds, summary->output_seconds, rate,
        hotbed::json_quote(args.output_dir).c_str());
  } else {
    std::printf("%s at t = %.4f s after %lld steps, %.1f s wall (%.3g particle-steps/s)\n",
                completed ? "finished" : "stopped (checkpoint written)", summary->time,
                static_cast<long long>(summary->steps), summary->wall_seconds, rate);
    std::printf("results: %s/results.h5 (ParaView: %s/results.xmf)\n", args.output_dir.c_str(),
                args.output_dir.c_str());
  }
  return completed ? 0 : 130;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run", "Run a case locally (no server)");
  run->add_option("case", args->case_file, "Case file (.json, .textproto)")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("-o,--output", args->output_dir, "Output directory")->required();
  run->add_option("--set", args->overrides,
                  "Override a case field by its proto path, e.g. gas.inlet_temperature_k=393.15");
  run->add_option("--threads", args->threads, "Threads (0: every core)")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--restart", args->restart, "Continue from this checkpoint.h5")
      ->check(CLI::ExistingFile);
  run->add_flag("--json", args->json, "One JSON object per line instead of the progress display");
  run->callback([args, &exit_code] { exit_code = run_case(*args); });
}

}  // namespace hotbed::cli
