#pragma once
// What the dashboard's listener (http_listener.h) holds at most, and how long it waits: the
// operator's knobs (hotbed-server --http-* flags, docs/operations.md "The dashboard's
// limits"). Event streams cost a socket and a subscription, not a thread, so the caps are
// about memory and fairness, not about threads.

#include <chrono>
#include <cstddef>

namespace hotbed::server {

struct HttpLimits {
  /// Open event streams, all identities (--http-max-streams); a stream beyond: 503.
  int max_streams = 1000;
  /// Open event streams of one identity (--http-max-streams-per-identity); beyond: 429.
  int max_streams_per_identity = 250;
  /// Connections that are not event streams: being read, answered, or idle between requests
  /// (--http-max-connections). A connection beyond is answered 503 at once and closed.
  int max_other_connections = 256;
  /// A request must arrive whole within this of its connection opening, or of the previous
  /// response on a kept-alive connection (--http-request-timeout); else the connection closes.
  std::chrono::milliseconds request_timeout{10'000};
  /// A client that reads nothing of what is sent to it for this long is disconnected.
  std::chrono::milliseconds write_timeout{30'000};
  /// Unsent bytes one event stream may hold before its reader counts as too slow.
  std::size_t max_stream_backlog = 4 << 20;
  /// Threads that run the handlers and make the streams' chunks.
  int workers = 4;
  /// What a refused client is told to wait (Retry-After) [s].
  int retry_after_s = 10;
};

}  // namespace hotbed::server
