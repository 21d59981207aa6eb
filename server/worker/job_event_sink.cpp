#include "server/worker/job_event_sink.h"

#include <algorithm>

#include "server/worker/job_events.h"

namespace hotbed::server {

void JobEventSink::log(std::string_view text) {
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    const std::string_view line = text.substr(begin, end - begin);
    if (!line.empty() || text.empty()) {
      const v1::LogLevel level = log_level_of(line);
      note(level, line);
      emit(kLogEventKind, log_event(level, line));
    }
    begin = end + 1;
  }
}

}  // namespace hotbed::server
