#pragma once
// A job's log.txt in its directory: one line per state change, warning and engine message,
// "2026-12-12T11:30:00.123Z INFO text". Written by the worker that runs the job, inside the
// server or on a cluster node. Thread-safe; a file that cannot be opened is silently absent
// (the events in the store still say everything).

#include <filesystem>
#include <fstream>
#include <mutex>
#include <string_view>

#include "hotbed/v1/service.pb.h"

namespace hotbed::server {

class JobLogFile {
 public:
  /// Appends to `file`; an empty path writes nothing.
  explicit JobLogFile(const std::filesystem::path& file);

  void note(v1::LogLevel level, std::string_view text);

 private:
  std::mutex mutex_;
  std::ofstream out_;
};

}  // namespace hotbed::server
