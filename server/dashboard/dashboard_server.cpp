#include "server/dashboard/dashboard_server.h"

#include <google/protobuf/util/json_util.h>
#include <spdlog/spdlog.h>

#include <mutex>
#include <set>

#include "hotbed/core/json_quote.h"
#include "hotbed/stats/defluidization.h"
#include "server/dashboard/browser_sessions.h"
#include "server/dashboard/job_event_stream.h"
#include "server/dashboard/web_assets.h"
#include "server/events/newest_frame.h"
#include "server/metrics/server_metrics.h"
#include "server/service/job_convert.h"

// Last: it brings <resolv.h>, whose `_res` macro breaks Eigen's headers if they follow.
#include <httplib.h>

namespace hotbed::server {

namespace {

constexpr const char* kJson = "application/json";
// Only this server's own files, no inline scripts: what a page could be made to run is ours.
constexpr const char* kContentSecurity =
    "default-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data:; "
    "frame-ancestors 'none'";

void json_error(httplib::Response& response, int status, const std::string& message) {
  response.status = status;
  response.set_content("{\"error\": " + json_quote(message) + "}", kJson);
}

std::string job_json(const JobRecord& record, const StreamHub& hub) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  std::string job;
  (void)google::protobuf::util::MessageToJsonString(to_proto(record, false), &job, options);
  double eta = 0.0;
  if (record.state == JobState::kRunning)
    if (auto frame = newest_frame(hub, record.id))
      eta = frame->progress().remaining_wall_seconds_estimate();
  return "{\"job\": " + job + ", \"eta_s\": " + std::to_string(eta) + "}";
}

// The token in a login body: {"token": "…"} or token=… (a form).
std::string login_token(const httplib::Request& request) {
  if (request.has_param("token")) return request.get_param_value("token");
  const std::string& body = request.body;
  const auto key = body.find("\"token\"");
  if (key == std::string::npos) return {};
  const auto open = body.find('"', body.find(':', key));
  const auto close = open == std::string::npos ? open : body.find('"', open + 1);
  if (close == std::string::npos) return {};
  return body.substr(open + 1, close - open - 1);
}

}  // namespace

// The event streams now open, so that stop() can end them.
struct DashboardServer::OpenStreams {
  std::mutex mutex;
  std::set<JobEventStream*> open;
  bool stopping = false;
};

DashboardServer::DashboardServer(JobStore& store, StreamHub& hub, Authenticator auth,
                                 ServerMetrics& metrics)
    : store_(store),
      hub_(hub),
      auth_(std::move(auth)),
      metrics_(metrics),
      sessions_(std::make_unique<BrowserSessions>()),
      http_(std::make_unique<httplib::Server>()),
      streams_(std::make_shared<OpenStreams>()) {
  http_->new_task_queue = [] { return new httplib::ThreadPool(kThreads); };
  routes();
}

DashboardServer::~DashboardServer() { stop(); }

std::optional<Viewer> DashboardServer::viewer(const httplib::Request& request) {
  if (!auth_.requires_tokens()) return Viewer{std::string(kLocalIdentity)};
  if (request.has_header("Authorization")) {
    if (auto who = auth_.identify(request.get_header_value("Authorization"))) return Viewer{*who};
    return std::nullopt;
  }
  const std::string session =
      cookie_value(request.get_header_value("Cookie"), BrowserSessions::kCookie);
  if (session.empty()) return std::nullopt;
  return sessions_->find(session);
}

void DashboardServer::routes() {
  httplib::Server& http = *http_;
  http.set_post_routing_handler([](const httplib::Request&, httplib::Response& response) {
    response.set_header("Content-Security-Policy", kContentSecurity);
    response.set_header("X-Content-Type-Options", "nosniff");
    response.set_header("Cache-Control", "no-store");
  });

  const auto page = [](const httplib::Request&, httplib::Response& response) {
    const WebAsset* index = find_web_asset("/index.html");
    response.set_content(reinterpret_cast<const char*>(index->data), index->size,
                         "text/html; charset=utf-8");
  };
  http.Get("/", page);
  http.Get("/favicon.ico",
           [](const httplib::Request&, httplib::Response& response) { response.status = 204; });
  http.Get(R"(/static/(.+))", [](const httplib::Request& request, httplib::Response& response) {
    const std::string path = "/" + request.matches[1].str();
    const WebAsset* asset = find_web_asset(path);
    if (asset == nullptr || path == "/index.html") return json_error(response, 404, "no such file");
    response.set_content(reinterpret_cast<const char*>(asset->data), asset->size,
                         std::string(content_type_of(path)));
  });

  http.Post("/api/login", [this](const httplib::Request& request, httplib::Response& response) {
    const std::string token = login_token(request);
    const auto who = auth_.identify("Bearer " + token);
    if (token.empty() || !who) return json_error(response, 401, "unknown token");
    const std::string session = sessions_->open(Viewer{*who});
    response.set_header("Set-Cookie", std::string(BrowserSessions::kCookie) + "=" + session +
                                          "; Path=/; HttpOnly; SameSite=Strict");
    response.set_content("{\"identity\": " + json_quote(*who) + "}", kJson);
  });
  http.Post("/api/logout", [this](const httplib::Request& request, httplib::Response& response) {
    sessions_->close(cookie_value(request.get_header_value("Cookie"), BrowserSessions::kCookie));
    response.set_header("Set-Cookie", std::string(BrowserSessions::kCookie) +
                                          "=; Path=/; HttpOnly; SameSite=Strict; Max-Age=0");
    response.set_content("{}", kJson);
  });

  // A handler of the API's data: 401 unless the caller is known, then `handler(who, …)`.
  const auto for_viewer = [this](auto handler) {
    return [this, handler](const httplib::Request& request, httplib::Response& response) {
      const auto who = viewer(request);
      if (!who) return json_error(response, 401, "log in with your token");
      handler(*who, request, response);
    };
  };

  http.Get("/api/me", for_viewer([this](const Viewer& who, const httplib::Request&,
                                        httplib::Response& response) {
             response.set_content(
                 "{\"identity\": " + json_quote(who.identity) +
                     ", \"alarm_threshold\": " + std::to_string(stats::kAlarmThreshold) +
                     ", \"tokens\": " + (auth_.requires_tokens() ? "true" : "false") +
                     ", \"version\": " + json_quote(HOTBED_VERSION) + "}",
                 kJson);
           }));

  http.Get("/api/jobs", for_viewer([this](const Viewer& who, const httplib::Request&,
                                          httplib::Response& response) {
             std::vector<JobRecord> jobs;
             std::string page_token;
             do {
               auto page = store_.list(who.identity, {}, JobStore::kMaxPageSize, page_token);
               if (!page) return json_error(response, 500, page.error().to_string());
               jobs.insert(jobs.end(), page->jobs.begin(), page->jobs.end());
               page_token = page->next_page_token;
             } while (!page_token.empty());
             std::string body = "{\"jobs\": [";
             for (auto it = jobs.rbegin(); it != jobs.rend(); ++it)
               body += (it == jobs.rbegin() ? "" : ", ") + job_json(*it, hub_);
             response.set_content(body + "]}", kJson);
           }));

  http.Get(R"(/api/jobs/(j-[0-9a-f]{16}))",
           for_viewer([this](const Viewer& who, const httplib::Request& request,
                             httplib::Response& response) {
             auto job = store_.get(who.identity, request.matches[1].str());
             if (!job) return json_error(response, 404, "no such job");
             response.set_content(job_json(*job, hub_), kJson);
           }));

  http.Get(R"(/api/jobs/(j-[0-9a-f]{16})/events)",
           for_viewer([this](const Viewer& who, const httplib::Request& request,
                             httplib::Response& response) {
             serve_events(who, request.matches[1].str(), request, response);
           }));

  http.Get("/metrics", [this](const httplib::Request& request, httplib::Response& response) {
    std::optional<std::string> owner;
    if (auth_.requires_tokens()) {
      const auto who = viewer(request);
      if (!who) return json_error(response, 401, "a bearer token is required");
      owner = who->identity;
    }
    response.set_content(metrics_.scrape(owner), "text/plain; version=0.0.4; charset=utf-8");
  });
}

void DashboardServer::serve_events(const Viewer& who, const std::string& job_id,
                                   const httplib::Request& request, httplib::Response& response) {
  if (!store_.get(who.identity, job_id)) return json_error(response, 404, "no such job");
  // A reconnecting EventSource names the last event it has; ?from= starts anywhere.
  std::int64_t from = 1;
  try {
    if (request.has_header("Last-Event-ID"))
      from = std::stoll(request.get_header_value("Last-Event-ID")) + 1;
    else if (request.has_param("from"))
      from = std::stoll(request.get_param_value("from"));
  } catch (const std::exception&) {
    return json_error(response, 400, "from: not a number");
  }
  auto stream = std::make_shared<JobEventStream>(store_, hub_, job_id, from);
  {
    std::lock_guard lock(streams_->mutex);
    if (streams_->stopping) return json_error(response, 503, "the server is stopping");
    streams_->open.insert(stream.get());
  }
  metrics_.dashboard_stream(+1);
  response.set_header("X-Accel-Buffering", "no");
  auto streams = streams_;
  ServerMetrics* metrics = &metrics_;
  response.set_chunked_content_provider(
      "text/event-stream",
      [stream](std::size_t, httplib::DataSink& sink) {
        auto chunk = stream->next();
        if (!chunk) {
          sink.done();
          return true;
        }
        return sink.write(chunk->data(), chunk->size());
      },
      [stream, streams, metrics](bool) {
        {
          std::lock_guard lock(streams->mutex);
          streams->open.erase(stream.get());
        }
        metrics->dashboard_stream(-1);
      });
}

Result<int> DashboardServer::start(const std::string& listen) {
  const auto colon = listen.rfind(':');
  if (colon == std::string::npos)
    return Error{"--http: HOST:PORT expected, got \"" + listen + "\""};
  std::string host = listen.substr(0, colon);
  if (host.size() > 1 && host.front() == '[' && host.back() == ']')
    host = host.substr(1, host.size() - 2);
  int port = 0;
  try {
    port = std::stoi(listen.substr(colon + 1));
  } catch (const std::exception&) {
    return Error{"--http: no port in \"" + listen + "\""};
  }
  if (port == 0) {
    port = http_->bind_to_any_port(host);
    if (port <= 0) return Error{"--http: cannot bind " + listen};
  } else if (!http_->bind_to_port(host, port)) {
    return Error{"--http: cannot bind " + listen};
  }
  thread_ = std::thread([this] { http_->listen_after_bind(); });
  return port;
}

void DashboardServer::stop() {
  {
    std::lock_guard lock(streams_->mutex);
    streams_->stopping = true;
    for (JobEventStream* s : streams_->open) s->cancel();
  }
  http_->stop();
  if (thread_.joinable()) thread_.join();
}

}  // namespace hotbed::server
