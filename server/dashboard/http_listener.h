#pragma once
// The dashboard's HTTP/1.1 listener: one event-loop thread (epoll) owns every socket, and a
// few worker threads run the handlers. An event stream is a socket in the loop, not a thread,
// so open pages cannot starve /metrics or the API: those always find a free worker, and the
// streams' own work (making their chunks) queues behind the requests'. The loop enforces the
// HttpLimits: a request must arrive whole within request_timeout (a connection that dribbles
// or never sends is closed, whatever it sends), connections that are not streams are capped
// on their own (answered 503 at once beyond), and a client that stops reading is dropped.
//
// A handler returns either a whole response, or the head of an event stream and its
// StreamSource, whose chunks the listener sends (chunked) whenever the source has news.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <unordered_map>
#include <vector>

#include "hotbed/core/error.h"
#include "server/dashboard/http_limits.h"
#include "server/dashboard/http_request.h"
#include "server/dashboard/http_response.h"

namespace hotbed::server {

/// The body of an open-ended response. poll() runs on a worker, never two at once.
class StreamSource {
 public:
  struct Poll {
    std::optional<std::string> data;                      ///< nullopt: the stream has ended
    std::chrono::steady_clock::time_point poll_again_at;  ///< unless news comes first
  };
  virtual ~StreamSource() = default;
  /// What to send now ("" for nothing); must not wait.
  virtual Poll poll() = 0;
  /// `news` (callable from any thread) makes the listener poll soon.
  virtual void on_news(std::function<void()> news) = 0;
};

/// What a handler answers.
struct HttpReply {
  HttpResponse response;                 ///< the whole response, or the stream's head
  std::shared_ptr<StreamSource> stream;  ///< set: an event stream follows the head
  std::function<void()> on_close;        ///< called once the stream's connection has closed
};

class HttpListener {
 public:
  using Handler = std::function<HttpReply(HttpRequest&)>;
  /// Called (on the loop thread) for each connection the limits close or refuse:
  /// "connections_full", "request_timeout", "slow_reader"; "out_of_descriptors" when accepting
  /// pauses for want of them.
  using RefusalHook = std::function<void(std::string_view reason)>;

  HttpListener(HttpLimits limits, Handler handler, RefusalHook refused);
  ~HttpListener();
  HttpListener(const HttpListener&) = delete;
  HttpListener& operator=(const HttpListener&) = delete;

  /// Binds HOST:PORT (port 0: any free one) and serves; returns the port, or why not.
  Result<int> start(const std::string& host, int port);
  /// Closes every connection (streams included) and stops the threads.
  void stop();

  struct Counts {
    int streams = 0;  ///< open event streams
    int other = 0;    ///< every other connection
  };
  Counts counts() const;

  const HttpLimits& limits() const { return limits_; }

 private:
  struct Connection;
  struct Completion;

  void loop();
  void accept_all(std::chrono::steady_clock::time_point now);
  void on_readable(Connection& c, std::chrono::steady_clock::time_point now);
  void try_request(Connection& c, std::chrono::steady_clock::time_point now);
  void on_reply(Connection& c, HttpReply reply, bool keep_alive,
                std::chrono::steady_clock::time_point now);
  void on_poll(Connection& c, StreamSource::Poll poll, std::chrono::steady_clock::time_point now);
  /// Sends what it can; false if the connection was closed.
  bool flush(Connection& c, std::chrono::steady_clock::time_point now);
  void maybe_poll(Connection& c, std::chrono::steady_clock::time_point now);
  void sweep(std::chrono::steady_clock::time_point now);
  void take_inbox(std::chrono::steady_clock::time_point now);
  void close(std::uint64_t id);
  void watch(Connection& c);

  void post(Completion completion);
  void wake(std::uint64_t id);
  void submit(bool request, std::function<void()> work);
  void work();

  const HttpLimits limits_;
  const Handler handler_;
  const RefusalHook refused_;

  int listen_fd_ = -1;
  int epoll_fd_ = -1;
  int wake_fd_ = -1;
  std::thread loop_thread_;
  std::vector<std::thread> workers_;
  bool stopping_ = false;  ///< loop thread's
  std::atomic<bool> stop_requested_{false};

  // Loop thread only.
  std::unordered_map<std::uint64_t, std::unique_ptr<Connection>> connections_;
  std::uint64_t next_id_ = 2;  // 0: the listening socket, 1: the wake eventfd
  std::chrono::steady_clock::time_point last_sweep_;
  /// Out of descriptors: accepting resumes then.
  std::optional<std::chrono::steady_clock::time_point> accept_paused_until_;
  std::atomic<int> streams_{0};
  std::atomic<int> other_{0};

  // From workers and stream sources to the loop.
  std::mutex inbox_mutex_;
  std::vector<Completion> inbox_;
  std::vector<std::uint64_t> news_;

  // From the loop to the workers: requests first, then the streams' polls.
  std::mutex work_mutex_;
  std::condition_variable work_ready_;
  std::deque<std::function<void()>> requests_;
  std::deque<std::function<void()>> polls_;
  bool workers_stop_ = false;
};

}  // namespace hotbed::server
