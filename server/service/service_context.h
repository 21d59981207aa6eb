#pragma once
// What the SimulationService's handlers and streaming reactors share: the store, the hub, the
// options, the executor for deferred work, stream quotas and the open watch streams (so that a
// shutdown can end them). Internal to server/service/.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "hotbed/params/case_params.h"
#include "server/queue/cancel_registry.h"
#include "server/service/case_check.h"
#include "server/service/task_runner.h"
#include "server/store/job_store.h"
#include "server/stream/stream_hub.h"

namespace hotbed::server {

/// How a SimulationService behaves; the server's flags end up here.
struct ServiceOptions {
  /// Where relative particle-file paths of submitted cases are looked up; empty: DATA/cases.
  std::filesystem::path case_base_dir;
  CaseLimits limits;
  int threads = 0;                 ///< --threads, reported by GetServerInfo [-]
  int max_concurrent = 1;          ///< --max-concurrent, reported by GetServerInfo [-]
  std::string executor = "local";  ///< --executor, reported by GetServerInfo
  bool tls = false;                ///< the server listens with TLS (a capability)
  /// A WatchJob stream that sent nothing for this long sends a Heartbeat.
  std::chrono::milliseconds heartbeat_interval{10000};
  int watch_batch = 256;               ///< events read from the store at a time per stream
  int max_streams = 1024;              ///< open WatchJob + FetchArtifact streams, server-wide
  int max_streams_per_identity = 128;  ///< the same, per identity
  /// Called after a job was queued (wakes the workers); may be empty.
  std::function<void()> on_submit;
  /// The measured throughput of one worker [particle-steps/s]; empty or <= 0: none yet.
  std::function<double()> throughput;
  /// The cost model's wall-time estimate [s] of a valid case with this many spheres on one
  /// worker (worker/cost_calibration.h); empty, or returning nothing: not calibrated yet.
  std::function<std::optional<double>(const params::CaseParams&, std::int64_t)> wall_estimate;
};

class WatchReactor;

/// The shared state; lives as long as the service and outlives every reactor's calls.
/// Threads of ServiceContext::io: two, so that one long hash does not hold up every submit.
inline constexpr int kIoThreads = 2;

struct ServiceContext {
  ServiceContext(JobStore& s, StreamHub& h, CancelRegistry* c, ServiceOptions o)
      : store(s), hub(h), cancels(c), options(std::move(o)) {}

  JobStore& store;
  StreamHub& hub;
  CancelRegistry* cancels;  ///< may be null (no workers in this process)
  ServiceOptions options;
  TaskRunner runner;  ///< watch streams' wake-ups and heartbeats: never waits on a disk
  /// The calls' slow work off gRPC's threads and off `runner`: unary calls (SQLite commits,
  /// files, building a case's spheres) and artifacts (hashing, reading chunks).
  TaskRunner io{kIoThreads};
  std::atomic<bool> shutting_down{false};

  /// Takes one stream slot for `identity`; false when a quota is used up.
  bool acquire_stream(const std::string& identity);
  /// Gives the slot back.
  void release_stream(const std::string& identity);
  /// Stream slots taken now, every identity.
  int open_streams();

  /// Open watch streams, so that begin_shutdown() can end them.
  void add_watch(std::uint64_t id, std::weak_ptr<WatchReactor> reactor);
  void remove_watch(std::uint64_t id);
  std::uint64_t next_watch_id() { return next_watch_id_++; }
  /// Ends every open watch stream with UNAVAILABLE.
  void end_watches();

  /// The measured throughput, 0 when none.
  double measured_throughput() const;

 private:
  std::mutex mutex_;
  int streams_ = 0;
  std::map<std::string, int> streams_by_identity_;
  std::map<std::uint64_t, std::weak_ptr<WatchReactor>> watches_;
  std::atomic<std::uint64_t> next_watch_id_{1};
};

}  // namespace hotbed::server
