#include "server/dashboard/http_listener.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace hotbed::server {

namespace {

using Clock = std::chrono::steady_clock;

constexpr std::uint64_t kListenTag = 0;
constexpr std::uint64_t kWakeTag = 1;
constexpr auto kSweepEvery = std::chrono::milliseconds(50);

std::string peer_address(const sockaddr_storage& addr) {
  char text[INET6_ADDRSTRLEN] = {};
  if (addr.ss_family == AF_INET) {
    const auto* a = reinterpret_cast<const sockaddr_in*>(&addr);
    inet_ntop(AF_INET, &a->sin_addr, text, sizeof text);
  } else if (addr.ss_family == AF_INET6) {
    const auto* a = reinterpret_cast<const sockaddr_in6*>(&addr);
    inet_ntop(AF_INET6, &a->sin6_addr, text, sizeof text);
  }
  return text;
}

}  // namespace

struct HttpListener::Connection {
  enum class Phase { kReading, kHandling, kWriting, kStreaming };
  int fd = -1;
  std::uint64_t id = 0;
  std::string peer;
  Phase phase = Phase::kReading;
  std::string in;
  std::string out;
  std::size_t out_sent = 0;
  bool close_after_write = false;
  /// kReading: when the request must be whole; otherwise: when unsent bytes must have gone.
  Clock::time_point deadline = Clock::time_point::max();
  bool watching_out = false;   ///< EPOLLOUT is asked for
  bool peer_closed = false;    ///< the client closed its side: answer what it asked, then close
  bool continue_sent = false;  ///< "100 Continue" answered to this request's Expect
  bool head_request = false;   ///< the request being answered is a HEAD: no body
  // An event stream's.
  std::shared_ptr<StreamSource> stream;
  std::function<void()> on_close;
  bool stream_ended = false;
  bool polling = false;  ///< a poll is on a worker
  bool news = false;     ///< the source had news since the last poll began
  Clock::time_point poll_at = Clock::time_point::max();
};

struct HttpListener::Completion {
  std::uint64_t id = 0;
  std::optional<HttpReply> reply;
  bool keep_alive = false;
  std::optional<StreamSource::Poll> poll;
};

HttpListener::HttpListener(HttpLimits limits, Handler handler, RefusalHook refused)
    : limits_(limits), handler_(std::move(handler)), refused_(std::move(refused)) {}

HttpListener::~HttpListener() { stop(); }

Result<int> HttpListener::start(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  if (getaddrinfo(host.empty() ? nullptr : host.c_str(), service.c_str(), &hints, &found) != 0)
    return Error{"--http: cannot resolve host \"" + host + "\""};
  std::string why = "no address";
  for (addrinfo* a = found; a != nullptr && listen_fd_ < 0; a = a->ai_next) {
    const int fd = socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd < 0) continue;
    const int one = 1;
    setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    if (bind(fd, a->ai_addr, a->ai_addrlen) == 0 && listen(fd, SOMAXCONN) == 0) {
      listen_fd_ = fd;
    } else {
      why = std::strerror(errno);
      ::close(fd);
    }
  }
  freeaddrinfo(found);
  if (listen_fd_ < 0) return Error{"--http: cannot bind " + host + ":" + service + ": " + why};

  sockaddr_storage bound{};
  socklen_t length = sizeof bound;
  getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&bound), &length);
  const int bound_port =
      ntohs(bound.ss_family == AF_INET6 ? reinterpret_cast<sockaddr_in6*>(&bound)->sin6_port
                                        : reinterpret_cast<sockaddr_in*>(&bound)->sin_port);

  epoll_fd_ = epoll_create1(EPOLL_CLOEXEC);
  wake_fd_ = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  epoll_event e{};
  e.events = EPOLLIN;
  e.data.u64 = kListenTag;
  epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, listen_fd_, &e);
  e.data.u64 = kWakeTag;
  epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, wake_fd_, &e);

  for (int i = 0; i < limits_.workers; ++i) workers_.emplace_back([this] { work(); });
  loop_thread_ = std::thread([this] { loop(); });
  return bound_port;
}

void HttpListener::stop() {
  if (stop_requested_.exchange(true)) return;
  if (loop_thread_.joinable()) {
    const std::uint64_t one = 1;
    (void)!write(wake_fd_, &one, sizeof one);
    loop_thread_.join();
  }
  {
    std::lock_guard lock(work_mutex_);
    workers_stop_ = true;
  }
  work_ready_.notify_all();
  for (std::thread& t : workers_) t.join();
  workers_.clear();
  // Replies of streams whose connection is gone still hold their on_close.
  std::vector<Completion> left;
  {
    std::lock_guard lock(inbox_mutex_);
    left.swap(inbox_);
  }
  for (Completion& c : left)
    if (c.reply && c.reply->on_close) c.reply->on_close();
  for (int fd : {listen_fd_, epoll_fd_, wake_fd_})
    if (fd >= 0) ::close(fd);
  listen_fd_ = epoll_fd_ = wake_fd_ = -1;
}

HttpListener::Counts HttpListener::counts() const { return {streams_.load(), other_.load()}; }

// ---- the loop ----

void HttpListener::loop() {
  epoll_event events[256];
  last_sweep_ = Clock::now();
  while (!stop_requested_.load()) {
    const int n = epoll_wait(epoll_fd_, events, 256, 50);
    const auto now = Clock::now();
    for (int i = 0; i < n; ++i) {
      const std::uint64_t tag = events[i].data.u64;
      if (tag == kListenTag) {
        accept_all(now);
        continue;
      }
      if (tag == kWakeTag) {
        std::uint64_t count = 0;
        (void)!read(wake_fd_, &count, sizeof count);
        take_inbox(now);
        continue;
      }
      const auto it = connections_.find(tag);
      if (it == connections_.end()) continue;
      Connection& c = *it->second;
      if (events[i].events & (EPOLLHUP | EPOLLERR)) {  // both ways closed: nobody to answer
        close(tag);
        continue;
      }
      if (events[i].events & EPOLLIN) {
        on_readable(c, now);
        if (!connections_.count(tag)) continue;
      }
      if (events[i].events & EPOLLOUT) flush(c, now);
    }
    if (now - last_sweep_ >= kSweepEvery) {
      last_sweep_ = now;
      sweep(now);
    }
  }
  std::vector<std::uint64_t> ids;
  for (const auto& [id, c] : connections_) ids.push_back(id);
  for (std::uint64_t id : ids) close(id);
}

void HttpListener::accept_all(Clock::time_point now) {
  for (;;) {
    sockaddr_storage addr{};
    socklen_t length = sizeof addr;
    const int fd = accept4(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &length,
                           SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) {
      // Out of descriptors: the listening socket stays readable, so stop asking for a while
      // (the rest wait in the backlog) instead of spinning.
      if (errno == EMFILE || errno == ENFILE) {
        epoll_ctl(epoll_fd_, EPOLL_CTL_DEL, listen_fd_, nullptr);
        accept_paused_until_ = now + std::chrono::milliseconds(200);
        if (refused_) refused_("out_of_descriptors");
      }
      return;
    }
    if (other_.load() >= limits_.max_other_connections) {
      // Told at once, never left hanging; the socket buffer takes this small answer whole.
      const std::string busy = serialize_response(
          json_error_response(503, "the dashboard holds as many connections as it may; retry later",
                              limits_.retry_after_s),
          false);
      (void)!send(fd, busy.data(), busy.size(), MSG_NOSIGNAL);
      ::close(fd);
      if (refused_) refused_("connections_full");
      continue;
    }
    const int one = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    auto c = std::make_unique<Connection>();
    c->fd = fd;
    c->id = next_id_++;
    c->peer = peer_address(addr);
    c->deadline = now + limits_.request_timeout;
    epoll_event e{};
    e.events = EPOLLIN;
    e.data.u64 = c->id;
    epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, fd, &e);
    ++other_;
    connections_.emplace(c->id, std::move(c));
  }
}

void HttpListener::on_readable(Connection& c, Clock::time_point now) {
  char buffer[16 * 1024];
  for (;;) {
    const ssize_t got = recv(c.fd, buffer, sizeof buffer, 0);
    if (got > 0) {
      // A stream's client has nothing to say; anything else is kept for the next request,
      // within what a request may hold.
      if (c.phase != Connection::Phase::kStreaming) c.in.append(buffer, std::size_t(got));
      if (c.in.size() > kMaxHeadBytes + kMaxBodyBytes + 4) return close(c.id);
      continue;
    }
    if (got == 0) {
      // A page that left, or a client that half-closed after its request: the latter is
      // still answered. EPOLLIN is dropped either way (a closed side stays readable).
      if (c.phase == Connection::Phase::kStreaming ||
          c.phase == Connection::Phase::kReading &&
              parse_request(c.in).outcome != RequestParse::Outcome::kComplete)
        return close(c.id);
      c.peer_closed = true;
      watch(c);
      break;
    }
    if (errno == EAGAIN || errno == EWOULDBLOCK) break;
    if (errno == EINTR) continue;
    return close(c.id);
  }
  if (c.phase == Connection::Phase::kReading) try_request(c, now);
}

void HttpListener::try_request(Connection& c, Clock::time_point now) {
  RequestParse parse = parse_request(c.in);
  if (parse.outcome == RequestParse::Outcome::kIncomplete) {
    if (parse.expects_continue && !c.continue_sent) {  // the client waits for leave to send
      c.continue_sent = true;
      c.out += "HTTP/1.1 100 Continue\r\n\r\n";
      flush(c, now);
    }
    return;
  }
  c.continue_sent = false;
  if (parse.outcome == RequestParse::Outcome::kBad) {
    c.in.clear();
    on_reply(c, HttpReply{json_error_response(parse.status, parse.reason), nullptr, nullptr}, false,
             now);
    return;
  }
  c.in.erase(0, parse.consumed);
  c.phase = Connection::Phase::kHandling;
  c.deadline = Clock::time_point::max();
  HttpRequest request = std::move(parse.request);
  request.peer = c.peer;
  c.head_request = request.method == "HEAD";
  const std::uint64_t id = c.id;
  submit(true, [this, id, request = std::move(request)]() mutable {
    Completion done;
    done.id = id;
    done.keep_alive = request.keep_alive;
    try {
      done.reply = handler_(request);
    } catch (const std::exception& error) {
      done.reply = HttpReply{json_error_response(500, error.what()), nullptr, nullptr};
    }
    post(std::move(done));
  });
}

void HttpListener::on_reply(Connection& c, HttpReply reply, bool keep_alive,
                            Clock::time_point now) {
  keep_alive = keep_alive && !c.peer_closed;
  if (!reply.stream) {
    c.out += serialize_response(reply.response, keep_alive, c.head_request);
    c.close_after_write = !keep_alive;
    c.phase = Connection::Phase::kWriting;
    flush(c, now);
    return;
  }
  c.out += serialize_stream_head(reply.response);
  c.phase = Connection::Phase::kStreaming;
  c.stream = std::move(reply.stream);
  c.on_close = std::move(reply.on_close);
  c.news = true;
  --other_;
  ++streams_;
  const std::uint64_t id = c.id;
  c.stream->on_news([this, id] { wake(id); });
  flush(c, now);
}

void HttpListener::on_poll(Connection& c, StreamSource::Poll poll, Clock::time_point now) {
  c.polling = false;
  if (!poll.data) {
    c.out += kLastChunk;
    c.stream_ended = true;
  } else {
    c.out += http_chunk(*poll.data);
    c.poll_at = poll.poll_again_at;
  }
  if (c.out.size() - c.out_sent > limits_.max_stream_backlog) {
    if (refused_) refused_("slow_reader");
    return close(c.id);
  }
  flush(c, now);
}

bool HttpListener::flush(Connection& c, Clock::time_point now) {
  const std::size_t before = c.out_sent;
  while (c.out_sent < c.out.size()) {
    const ssize_t sent =
        send(c.fd, c.out.data() + c.out_sent, c.out.size() - c.out_sent, MSG_NOSIGNAL);
    if (sent > 0) {
      c.out_sent += std::size_t(sent);
    } else if (sent < 0 && errno == EINTR) {
      continue;
    } else if (sent < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      break;
    } else {
      close(c.id);
      return false;
    }
  }
  const bool drained = c.out_sent == c.out.size();
  if (drained) {
    c.out.clear();
    c.out_sent = 0;
  }
  // Bytes waiting: the reader has write_timeout from the last progress (or from now, if none
  // went) to take them.
  if (c.phase != Connection::Phase::kReading) {
    if (drained)
      c.deadline = Clock::time_point::max();
    else if (c.out_sent != before || c.deadline == Clock::time_point::max())
      c.deadline = now + limits_.write_timeout;
  }
  if (drained != !c.watching_out) {
    c.watching_out = !drained;
    watch(c);
  }
  if (!drained) return true;

  if (c.phase == Connection::Phase::kWriting) {
    if (c.close_after_write) {
      close(c.id);
      return false;
    }
    c.phase = Connection::Phase::kReading;
    c.deadline = now + limits_.request_timeout;
    try_request(c, now);  // a pipelined request may be here already
  } else if (c.phase == Connection::Phase::kStreaming) {
    if (c.stream_ended) {
      close(c.id);
      return false;
    }
    maybe_poll(c, now);
  }
  return true;
}

void HttpListener::maybe_poll(Connection& c, Clock::time_point now) {
  if (c.phase != Connection::Phase::kStreaming || c.polling || c.stream_ended) return;
  if (!c.news && now < c.poll_at) return;
  if (!c.out.empty()) return;  // the reader first takes what it has
  c.polling = true;
  c.news = false;
  const std::uint64_t id = c.id;
  submit(false, [this, id, stream = c.stream] {
    Completion done;
    done.id = id;
    done.poll = stream->poll();
    post(std::move(done));
  });
}

void HttpListener::sweep(Clock::time_point now) {
  if (accept_paused_until_ && now >= *accept_paused_until_) {
    accept_paused_until_.reset();
    epoll_event e{};
    e.events = EPOLLIN;
    e.data.u64 = kListenTag;
    epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, listen_fd_, &e);
  }
  std::vector<std::pair<std::uint64_t, const char*>> expired;
  for (auto& [id, c] : connections_) {
    if (now >= c->deadline)
      expired.emplace_back(
          id, c->phase == Connection::Phase::kReading ? "request_timeout" : "slow_reader");
    else
      maybe_poll(*c, now);
  }
  for (const auto& [id, reason] : expired) {
    // An idle kept-alive connection that sent nothing is not refused, only closed.
    const Connection& c = *connections_.at(id);
    const bool idle = c.phase == Connection::Phase::kReading && c.in.empty();
    if (refused_ && !idle) refused_(reason);
    close(id);
  }
}

void HttpListener::take_inbox(Clock::time_point now) {
  std::vector<Completion> done;
  std::vector<std::uint64_t> news;
  {
    std::lock_guard lock(inbox_mutex_);
    done.swap(inbox_);
    news.swap(news_);
  }
  for (Completion& d : done) {
    const auto it = connections_.find(d.id);
    if (it == connections_.end()) {
      if (d.reply && d.reply->on_close) d.reply->on_close();  // the client left meanwhile
      continue;
    }
    if (d.reply)
      on_reply(*it->second, std::move(*d.reply), d.keep_alive, now);
    else if (d.poll)
      on_poll(*it->second, std::move(*d.poll), now);
  }
  for (std::uint64_t id : news) {
    const auto it = connections_.find(id);
    if (it == connections_.end()) continue;
    it->second->news = true;
    maybe_poll(*it->second, now);
  }
}

void HttpListener::watch(Connection& c) {
  epoll_event e{};
  e.events = (c.peer_closed ? 0u : EPOLLIN) | (c.watching_out ? EPOLLOUT : 0u);
  e.data.u64 = c.id;
  epoll_ctl(epoll_fd_, EPOLL_CTL_MOD, c.fd, &e);
}

void HttpListener::close(std::uint64_t id) {
  const auto it = connections_.find(id);
  if (it == connections_.end()) return;
  std::unique_ptr<Connection> c = std::move(it->second);
  connections_.erase(it);
  epoll_ctl(epoll_fd_, EPOLL_CTL_DEL, c->fd, nullptr);
  ::close(c->fd);
  if (c->stream) {
    c->stream->on_news(nullptr);  // a poll still queued may keep the source alive a while
    --streams_;
    if (c->on_close) c->on_close();
  } else {
    --other_;
  }
}

// ---- between the threads ----

void HttpListener::post(Completion completion) {
  {
    std::lock_guard lock(inbox_mutex_);
    inbox_.push_back(std::move(completion));
  }
  const std::uint64_t one = 1;
  (void)!write(wake_fd_, &one, sizeof one);
}

void HttpListener::wake(std::uint64_t id) {
  {
    std::lock_guard lock(inbox_mutex_);
    news_.push_back(id);
  }
  const std::uint64_t one = 1;
  (void)!write(wake_fd_, &one, sizeof one);
}

void HttpListener::submit(bool request, std::function<void()> work) {
  {
    std::lock_guard lock(work_mutex_);
    (request ? requests_ : polls_).push_back(std::move(work));
  }
  work_ready_.notify_one();
}

void HttpListener::work() {
  for (;;) {
    std::function<void()> task;
    {
      std::unique_lock lock(work_mutex_);
      work_ready_.wait(lock,
                       [&] { return workers_stop_ || !requests_.empty() || !polls_.empty(); });
      if (workers_stop_) return;
      std::deque<std::function<void()>>& from = requests_.empty() ? polls_ : requests_;
      task = std::move(from.front());
      from.pop_front();
    }
    task();
  }
}

}  // namespace hotbed::server
