#pragma once
// The dashboard of hotbed-server (--http HOST:PORT, loopback by default): a page that follows
// the jobs live in a browser, its JSON and event-stream API, and /metrics for Prometheus,
// served by an event-driven listener of its own (http_listener.h) within the HttpLimits: open
// pages hold sockets, not threads, so they never stall /metrics or the API; event streams are
// capped in all and per identity (stream_quota.h), and wrong tokens back off per client
// address (login_backoff.h). Who may see what is decided as for the gRPC
// API (auth.h): a bearer token in an Authorization header, or a browser session made from one
// (browser_sessions.h), names an identity, and only that identity's jobs are ever shown;
// another identity's job reads as absent (404). On loopback without a tokens file every
// caller is the one local identity.
//
//   GET  /                          the page (web/index.html; the views are client-side)
//   GET  /static/…                  its script and styles, uPlot (web_assets.h)
//   POST /api/login   {"token": …}  a session cookie for the token's identity; 401 if unknown
//   POST /api/logout
//   GET  /api/me                    {"identity", "alarm_threshold", "version"}
//   GET  /api/jobs                  the identity's jobs, newest first, each with "eta_s"
//   GET  /api/jobs/<id>             one job
//   GET  /api/jobs/<id>/events      its events as Server-Sent Events (job_event_stream.h)
//   GET  /metrics                   Prometheus text format (server_metrics.h)

#include <memory>
#include <string>
#include <variant>

#include "hotbed/core/error.h"
#include "server/dashboard/browser_sessions.h"
#include "server/dashboard/http_listener.h"
#include "server/dashboard/login_backoff.h"
#include "server/dashboard/sse_message_cache.h"
#include "server/dashboard/stream_quota.h"
#include "server/service/auth.h"
#include "server/store/job_store.h"
#include "server/stream/stream_hub.h"

namespace hotbed::server {

class ServerMetrics;

class DashboardServer {
 public:
  DashboardServer(JobStore& store, StreamHub& hub, Authenticator auth, ServerMetrics& metrics,
                  HttpLimits limits = {});
  ~DashboardServer();
  DashboardServer(const DashboardServer&) = delete;
  DashboardServer& operator=(const DashboardServer&) = delete;

  /// Binds `listen` (HOST:PORT; port 0: any free one) and serves on threads of its own;
  /// returns the port, or why it could not bind.
  Result<int> start(const std::string& listen);
  /// Ends the open event streams and stops serving.
  void stop();

 private:
  HttpReply handle(HttpRequest& request);
  HttpReply route(HttpRequest& request);
  /// Who is asking, or the refusal to send: 401 for no (or a wrong) token, 429 while the
  /// client's address is shut out by the login backoff.
  std::variant<Viewer, HttpResponse> viewer(const HttpRequest& request);
  /// A token presented by `request.peer`: its identity, or the refusal (counted and logged).
  std::variant<std::string, HttpResponse> check_token(const HttpRequest& request,
                                                      const std::string& token, bool login);
  HttpReply login(const HttpRequest& request);
  HttpReply jobs(const Viewer& who);
  HttpReply events(const Viewer& who, const std::string& job_id, const HttpRequest& request);
  HttpReply metrics(const HttpRequest& request);

  JobStore& store_;
  StreamHub& hub_;
  Authenticator auth_;
  ServerMetrics& metrics_;
  BrowserSessions sessions_;
  LoginBackoff backoff_;
  StreamQuota quota_;
  SseMessageCache messages_;
  std::unique_ptr<HttpListener> listener_;
};

}  // namespace hotbed::server
