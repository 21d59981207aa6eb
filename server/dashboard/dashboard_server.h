#pragma once
// The dashboard of hotbed-server (--http HOST:PORT, loopback by default): a page that follows
// the jobs live in a browser, its JSON and event-stream API, and /metrics for Prometheus,
// served by cpp-httplib on threads of its own. Who may see what is decided as for the gRPC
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
#include <thread>

#include "hotbed/core/error.h"
#include "server/service/auth.h"
#include "server/store/job_store.h"
#include "server/stream/stream_hub.h"

namespace httplib {
class Server;
class Request;
class Response;
}  // namespace httplib

namespace hotbed::server {

class ServerMetrics;
class BrowserSessions;
struct Viewer;

class DashboardServer {
 public:
  /// Threads that serve requests; each open event stream holds one.
  static constexpr int kThreads = 64;

  DashboardServer(JobStore& store, StreamHub& hub, Authenticator auth, ServerMetrics& metrics);
  ~DashboardServer();
  DashboardServer(const DashboardServer&) = delete;
  DashboardServer& operator=(const DashboardServer&) = delete;

  /// Binds `listen` (HOST:PORT; port 0: any free one) and serves on a thread of its own;
  /// returns the port, or why it could not bind.
  Result<int> start(const std::string& listen);
  /// Ends the open event streams and stops serving.
  void stop();

 private:
  void routes();
  /// Who is asking; nullopt when tokens are required and none (or a wrong one) came.
  std::optional<Viewer> viewer(const httplib::Request& request);
  void serve_events(const Viewer& who, const std::string& job_id, const httplib::Request& request,
                    httplib::Response& response);

  JobStore& store_;
  StreamHub& hub_;
  Authenticator auth_;
  ServerMetrics& metrics_;
  std::unique_ptr<BrowserSessions> sessions_;
  std::unique_ptr<httplib::Server> http_;
  std::thread thread_;
  struct OpenStreams;
  std::shared_ptr<OpenStreams> streams_;
};

}  // namespace hotbed::server
