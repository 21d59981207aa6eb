#pragma once
// The Server-Sent-Event messages of a job's recent events, made once and shared by every
// event stream of that job: a hundred pages of one job would otherwise turn each frame into
// JSON a hundred times (job_event_stream.h). Holds the newest kPerJob messages of each of the
// kJobs jobs streamed most recently; what it dropped is simply made again. Thread-safe.

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace hotbed::server {

class SseMessageCache {
 public:
  static constexpr std::size_t kPerJob = 512;
  static constexpr std::size_t kJobs = 64;

  struct Message {
    std::string text;       ///< "id: …\nevent: …\ndata: …\n\n"
    bool terminal = false;  ///< the job's terminal state change
  };

  /// The message of event `seq` of `job_id`, if made before and still held.
  std::shared_ptr<const Message> find(const std::string& job_id, std::int64_t seq);
  void put(const std::string& job_id, std::int64_t seq, std::shared_ptr<const Message> message);

 private:
  struct Job {
    std::map<std::int64_t, std::shared_ptr<const Message>> by_seq;
    std::uint64_t last_used = 0;
  };

  std::mutex mutex_;
  std::map<std::string, Job> jobs_;
  std::uint64_t clock_ = 0;
};

}  // namespace hotbed::server
