#include "server/worker/job_log_file.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>

namespace hotbed::server {

namespace {

// Now as "2026-12-12T11:30:00.123Z".
std::string utc_now_text() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[64];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(ms));
  return text;
}

std::string_view level_name(v1::LogLevel level) {
  switch (level) {
    case v1::LOG_LEVEL_DEBUG:
      return "DEBUG";
    case v1::LOG_LEVEL_WARNING:
      return "WARNING";
    case v1::LOG_LEVEL_ERROR:
      return "ERROR";
    default:
      return "INFO";
  }
}

}  // namespace

JobLogFile::JobLogFile(const std::filesystem::path& file) {
  if (!file.empty()) out_.open(file, std::ios::app);
}

void JobLogFile::note(v1::LogLevel level, std::string_view text) {
  std::lock_guard lock(mutex_);
  if (!out_.is_open()) return;
  out_ << utc_now_text() << ' ' << level_name(level) << ' ' << text << '\n';
  out_.flush();
}

}  // namespace hotbed::server
