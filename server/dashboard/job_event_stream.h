#pragma once
// One job's events for a browser, as Server-Sent Events (the dashboard's live view): every
// stored event from a given seq on, as
//     id: <seq>\nevent: <kind>\ndata: <the hotbed.v1.JobEvent as JSON>\n\n
// then "event: end" once the job's terminal state change is sent. A comment line every
// kHeartbeat while nothing happens keeps proxies from closing the connection. A browser that
// loses the connection reconnects with Last-Event-ID and resumes after that seq, so its view
// has no gap and no duplicate. Events come from the StreamHub's recent ones while the job
// runs, from the store otherwise. The dashboard's listener (http_listener.h) polls it when the
// hub has news for the job, or when its poll_again_at comes; a poll never waits.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "hotbed/v1/service.pb.h"
#include "server/dashboard/http_listener.h"
#include "server/dashboard/sse_message_cache.h"
#include "server/events/job_transition.h"
#include "server/store/job_store.h"
#include "server/stream/stream_hub.h"

namespace hotbed::server {

class JobEventStream : public StreamSource {
 public:
  static constexpr auto kHeartbeat = std::chrono::seconds(10);
  /// Events per chunk.
  static constexpr int kBatch = 128;

  /// `cache` (optional) shares the messages with the job's other streams.
  JobEventStream(JobStore& store, StreamHub& hub, std::string job_id, std::int64_t from_seq,
                 SseMessageCache* cache = nullptr);
  ~JobEventStream() override;
  JobEventStream(const JobEventStream&) = delete;
  JobEventStream& operator=(const JobEventStream&) = delete;

  /// The next chunk: events, a heartbeat comment once kHeartbeat has passed without one, or
  /// ""; nullopt once the end was sent (or the job is gone).
  Poll poll() override;
  void on_news(std::function<void()> news) override;

 private:
  StreamHub::Listener listener();
  /// The events from next_seq_ on as SSE messages ("" if none; nullopt if the job is gone).
  std::optional<std::string> read_events();
  /// One event's message, from the cache or made (and cached); nullptr if it cannot be made.
  std::shared_ptr<const SseMessageCache::Message> message_of(const JobEvent& event);

  JobStore& store_;
  StreamHub& hub_;
  SseMessageCache* cache_;
  const std::string job_id_;
  std::int64_t next_seq_;
  std::int64_t hub_token_ = 0;
  bool ended_ = false;
  bool batch_full_ = false;  ///< the last read_events() stopped at kBatch: more are waiting
  std::chrono::steady_clock::time_point last_sent_;
  std::optional<std::chrono::steady_clock::time_point> terminal_seen_;

  // Where the hub's listener passes news on. Shared with the listener, so that a hub thread
  // that copied the listener just before this stream went away still finds it alive; the
  // destructor empties it first.
  struct NewsRelay {
    std::mutex mutex;
    std::function<void()> news;
  };
  std::shared_ptr<NewsRelay> relay_ = std::make_shared<NewsRelay>();
};

/// One SSE message: "id: …\nevent: …\ndata: …\n\n" (data on one line).
std::string sse_message(std::int64_t id, std::string_view event, std::string_view data);

/// A JobEvent as JSON with the proto's field names and every plain field (a time of 0 too);
/// nullopt if it cannot be printed.
std::optional<std::string> job_event_json(const v1::JobEvent& event);

}  // namespace hotbed::server
