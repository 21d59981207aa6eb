#include "server/dashboard/dashboard_server.h"

#include <google/protobuf/util/json_util.h>
#include <spdlog/spdlog.h>

#include <regex>

#include "hotbed/core/json_quote.h"
#include "hotbed/stats/defluidization.h"
#include "server/dashboard/job_event_stream.h"
#include "server/dashboard/web_assets.h"
#include "server/events/newest_frame.h"
#include "server/metrics/server_metrics.h"
#include "server/service/job_convert.h"

namespace hotbed::server {

namespace {

constexpr const char* kJson = "application/json";
// Only this server's own files, no inline scripts: what a page could be made to run is ours.
constexpr const char* kContentSecurity =
    "default-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data:; "
    "frame-ancestors 'none'";

HttpReply reply(HttpResponse response) { return HttpReply{std::move(response), nullptr, nullptr}; }

HttpReply json_reply(std::string body) {
  HttpResponse response;
  response.set_content(std::move(body), kJson);
  return reply(std::move(response));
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

// The token in a login body: {"token": "…"} or token=… (a form, or the query).
std::string login_token(const HttpRequest& request) {
  if (auto token = request.param("token")) return *token;
  const std::string& body = request.body;
  const auto key = body.find("\"token\"");
  if (key == std::string::npos) return {};
  const auto open = body.find('"', body.find(':', key));
  const auto close = open == std::string::npos ? open : body.find('"', open + 1);
  if (close == std::string::npos) return {};
  return body.substr(open + 1, close - open - 1);
}

// "Bearer <token>" → "<token>"; "" if the header is not a bearer token.
std::string bearer_token(const std::string& authorization) {
  constexpr std::string_view kBearer = "Bearer ";
  if (!authorization.starts_with(kBearer)) return {};
  return authorization.substr(kBearer.size());
}

bool matches(const std::regex& pattern, HttpRequest& request) {
  std::smatch found;
  if (!std::regex_match(request.path, found, pattern)) return false;
  request.matches.assign(found.begin(), found.end());
  return true;
}

}  // namespace

DashboardServer::DashboardServer(JobStore& store, StreamHub& hub, Authenticator auth,
                                 ServerMetrics& metrics, HttpLimits limits)
    : store_(store),
      hub_(hub),
      auth_(std::move(auth)),
      metrics_(metrics),
      quota_(limits.max_streams, limits.max_streams_per_identity) {
  listener_ = std::make_unique<HttpListener>(
      limits, [this](HttpRequest& request) { return handle(request); },
      [this](std::string_view reason) {
        metrics_.dashboard_refused(std::string(reason));
        spdlog::warn("event=dashboard_refused reason={}", reason);
      });
  metrics_.count_dashboard_connections_with([listener = listener_.get()] {
    const auto counts = listener->counts();
    return counts.streams + counts.other;
  });
}

DashboardServer::~DashboardServer() { stop(); }

std::variant<std::string, HttpResponse> DashboardServer::check_token(const HttpRequest& request,
                                                                     const std::string& token,
                                                                     bool login) {
  const auto now = LoginBackoff::Clock::now();
  if (const auto wait = backoff_.shut_out_for(request.peer, now); wait.count() > 0) {
    const int retry = retry_after_seconds(wait);
    metrics_.login_refused("backoff");
    spdlog::warn("event=login_refused reason=backoff peer={} path={} retry_after_s={}",
                 request.peer, request.path, retry);
    return json_error_response(429, "too many wrong tokens from this address; retry later", retry);
  }
  if (auto who = auth_.identify("Bearer " + token); who && !token.empty()) return *who;
  const auto shut = backoff_.failed(request.peer, now);
  metrics_.login_refused("unknown_token");
  spdlog::warn("event=login_refused reason=unknown_token peer={} path={} shut_out_s={}",
               request.peer, request.path, shut.count() > 0 ? retry_after_seconds(shut) : 0);
  return json_error_response(401, login ? "unknown token" : "log in with your token");
}

std::variant<Viewer, HttpResponse> DashboardServer::viewer(const HttpRequest& request) {
  if (!auth_.requires_tokens()) return Viewer{std::string(kLocalIdentity)};
  // Only a bearer token is checked: another scheme (a proxy's Basic credentials) is not ours
  // to judge, and the session cookie decides.
  if (const std::string token = bearer_token(request.header("authorization")); !token.empty()) {
    auto checked = check_token(request, token, false);
    if (auto* refusal = std::get_if<HttpResponse>(&checked)) return std::move(*refusal);
    return Viewer{std::get<std::string>(checked)};
  }
  // Session ids are 256 random bits: guessing one needs no backoff to be hopeless.
  const std::string session = cookie_value(request.header("cookie"), BrowserSessions::kCookie);
  if (!session.empty())
    if (auto who = sessions_.find(session)) return *who;
  return json_error_response(401, "log in with your token");
}

HttpReply DashboardServer::handle(HttpRequest& request) {
  HttpReply answer = route(request);
  HttpResponse& response = answer.response;
  response.set_header("Content-Security-Policy", kContentSecurity);
  response.set_header("X-Content-Type-Options", "nosniff");
  response.set_header("Cache-Control", "no-store");
  return answer;
}

HttpReply DashboardServer::route(HttpRequest& request) {
  static const std::regex kStatic(R"(/static/(.+))");
  static const std::regex kJob(R"(/api/jobs/(j-[0-9a-f]{16}))");
  static const std::regex kEvents(R"(/api/jobs/(j-[0-9a-f]{16})/events)");
  static const std::regex kBed(R"(/api/jobs/(j-[0-9a-f]{16})/bed)");

  if (request.method == "POST") {
    if (request.path == "/api/login") return login(request);
    if (request.path == "/api/logout") {
      sessions_.close(cookie_value(request.header("cookie"), BrowserSessions::kCookie));
      HttpReply out = json_reply("{}");
      out.response.set_header("Set-Cookie", std::string(BrowserSessions::kCookie) +
                                                "=; Path=/; HttpOnly; SameSite=Strict; Max-Age=0");
      return out;
    }
    return reply(json_error_response(404, "no such page"));
  }
  if (request.method != "GET" && request.method != "HEAD")
    return reply(json_error_response(405, "GET, HEAD or POST only"));

  if (request.path == "/") {
    const WebAsset* index = find_web_asset("/index.html");
    HttpResponse page;
    page.set_content(std::string(reinterpret_cast<const char*>(index->data), index->size),
                     "text/html; charset=utf-8");
    return reply(std::move(page));
  }
  if (request.path == "/favicon.ico") {
    HttpResponse none;
    none.status = 204;
    return reply(std::move(none));
  }
  if (matches(kStatic, request)) {
    const std::string path = "/" + request.matches[1];
    const WebAsset* asset = find_web_asset(path);
    if (asset == nullptr || path == "/index.html")
      return reply(json_error_response(404, "no such file"));
    HttpResponse file;
    file.set_content(std::string(reinterpret_cast<const char*>(asset->data), asset->size),
                     std::string(content_type_of(path)));
    return reply(std::move(file));
  }
  if (request.path == "/metrics") return metrics(request);
  if (!request.path.starts_with("/api/")) return reply(json_error_response(404, "no such page"));

  auto who = viewer(request);
  if (auto* refusal = std::get_if<HttpResponse>(&who)) return reply(std::move(*refusal));
  const Viewer& viewer = std::get<Viewer>(who);
  if (request.path == "/api/me")
    return json_reply("{\"identity\": " + json_quote(viewer.identity) +
                      ", \"alarm_threshold\": " + std::to_string(stats::kAlarmThreshold) +
                      ", \"tokens\": " + (auth_.requires_tokens() ? "true" : "false") +
                      ", \"version\": " + json_quote(HOTBED_VERSION) + "}");
  if (request.path == "/api/jobs") return jobs(viewer);
  if (matches(kJob, request)) {
    auto job = store_.get(viewer.identity, request.matches[1]);
    if (!job) return reply(json_error_response(404, "no such job"));
    return json_reply(job_json(*job, hub_));
  }
  if (matches(kBed, request)) {
    if (!store_.get(viewer.identity, request.matches[1]))
      return reply(json_error_response(404, "no such job"));
    auto picture = hub_.pictures().get(request.matches[1]);
    if (!picture) return reply(json_error_response(404, "no picture of this bed yet"));
    return json_reply(*picture);
  }
  if (matches(kEvents, request)) {
    if (request.method == "HEAD")
      return reply(json_error_response(405, "an event stream has no HEAD"));
    return events(viewer, request.matches[1], request);
  }
  return reply(json_error_response(404, "no such page"));
}

HttpReply DashboardServer::login(const HttpRequest& request) {
  auto checked = check_token(request, login_token(request), true);
  if (auto* refusal = std::get_if<HttpResponse>(&checked)) return reply(std::move(*refusal));
  const std::string& who = std::get<std::string>(checked);
  const std::string session = sessions_.open(Viewer{who});
  HttpReply out = json_reply("{\"identity\": " + json_quote(who) + "}");
  out.response.set_header("Set-Cookie", std::string(BrowserSessions::kCookie) + "=" + session +
                                            "; Path=/; HttpOnly; SameSite=Strict");
  return out;
}

HttpReply DashboardServer::jobs(const Viewer& who) {
  std::vector<JobRecord> jobs;
  std::string page_token;
  do {
    auto page = store_.list(who.identity, {}, JobStore::kMaxPageSize, page_token);
    if (!page) return reply(json_error_response(500, page.error().to_string()));
    jobs.insert(jobs.end(), page->jobs.begin(), page->jobs.end());
    page_token = page->next_page_token;
  } while (!page_token.empty());
  std::string body = "{\"jobs\": [";
  for (auto it = jobs.rbegin(); it != jobs.rend(); ++it)
    body += (it == jobs.rbegin() ? "" : ", ") + job_json(*it, hub_);
  return json_reply(body + "]}");
}

HttpReply DashboardServer::metrics(const HttpRequest& request) {
  std::optional<std::string> owner;
  if (auth_.requires_tokens()) {
    auto who = viewer(request);
    if (auto* refusal = std::get_if<HttpResponse>(&who)) return reply(std::move(*refusal));
    owner = std::get<Viewer>(who).identity;
  }
  HttpResponse text;
  text.set_content(metrics_.scrape(owner), "text/plain; version=0.0.4; charset=utf-8");
  return reply(std::move(text));
}

HttpReply DashboardServer::events(const Viewer& who, const std::string& job_id,
                                  const HttpRequest& request) {
  if (!store_.get(who.identity, job_id)) return reply(json_error_response(404, "no such job"));
  // A reconnecting EventSource names the last event it has; ?from= starts anywhere.
  std::int64_t from = 1;
  try {
    if (request.has_header("last-event-id"))
      from = std::stoll(request.header("last-event-id")) + 1;
    else if (auto given = request.param("from"))
      from = std::stoll(*given);
  } catch (const std::exception&) {
    return reply(json_error_response(400, "from: not a number"));
  }
  const int retry = listener_->limits().retry_after_s;
  switch (quota_.acquire(who.identity)) {
    case StreamQuota::Admission::kServerFull:
      metrics_.dashboard_refused("streams_full");
      spdlog::warn("event=dashboard_refused reason=streams_full identity={}", who.identity);
      return reply(
          json_error_response(503, "the dashboard holds as many event streams as it may", retry));
    case StreamQuota::Admission::kIdentityFull:
      metrics_.dashboard_refused("identity_streams_full");
      spdlog::warn("event=dashboard_refused reason=identity_streams_full identity={}",
                   who.identity);
      return reply(json_error_response(
          429, "this identity has as many event streams open as it may", retry));
    case StreamQuota::Admission::kAdmitted:
      break;
  }
  metrics_.dashboard_stream(+1);
  HttpReply out;
  out.response.content_type = "text/event-stream";
  out.response.set_header("X-Accel-Buffering", "no");
  out.stream = std::make_shared<JobEventStream>(store_, hub_, job_id, from, &messages_);
  out.on_close = [this, identity = who.identity] {
    quota_.release(identity);
    metrics_.dashboard_stream(-1);
  };
  return out;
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
  if (port < 0 || port > 65535) return Error{"--http: port out of range in \"" + listen + "\""};
  return listener_->start(host, port);
}

void DashboardServer::stop() { listener_->stop(); }

}  // namespace hotbed::server
