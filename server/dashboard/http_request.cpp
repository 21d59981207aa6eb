#include "server/dashboard/http_request.h"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace hotbed::server {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

RequestParse bad(int status, std::string reason) {
  RequestParse p;
  p.outcome = RequestParse::Outcome::kBad;
  p.status = status;
  p.reason = std::move(reason);
  return p;
}

}  // namespace

const std::string& HttpRequest::header(const std::string& name) const {
  static const std::string kNone;
  const auto it = headers.find(name);
  return it == headers.end() ? kNone : it->second;
}

std::optional<std::string> HttpRequest::param(const std::string& name) const {
  if (const auto it = query.find(name); it != query.end()) return it->second;
  if (header("content-type").starts_with("application/x-www-form-urlencoded")) {
    const auto form = parse_query(body);
    if (const auto it = form.find(name); it != form.end()) return it->second;
  }
  return std::nullopt;
}

std::string percent_decode(std::string_view text, bool plus_is_space) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '%' && i + 2 < text.size()) {
      const int hi = hex_digit(text[i + 1]);
      const int lo = hex_digit(text[i + 2]);
      if (hi >= 0 && lo >= 0) {
        out += static_cast<char>(hi * 16 + lo);
        i += 2;
        continue;
      }
    }
    out += (c == '+' && plus_is_space) ? ' ' : c;
  }
  return out;
}

std::map<std::string, std::string> parse_query(std::string_view query) {
  std::map<std::string, std::string> params;
  while (!query.empty()) {
    const std::size_t amp = query.find('&');
    const std::string_view pair = query.substr(0, amp);
    query = amp == std::string_view::npos ? std::string_view{} : query.substr(amp + 1);
    if (pair.empty()) continue;
    const std::size_t eq = pair.find('=');
    const std::string key = percent_decode(pair.substr(0, eq), true);
    const std::string value =
        eq == std::string_view::npos ? std::string{} : percent_decode(pair.substr(eq + 1), true);
    params.emplace(key, value);
  }
  return params;
}

RequestParse parse_request(std::string_view whole) {
  std::string_view buffer = whole;
  while (buffer.starts_with("\r\n")) buffer.remove_prefix(2);
  const std::size_t skipped = whole.size() - buffer.size();
  const std::size_t head_end = buffer.find("\r\n\r\n");
  if (head_end == std::string_view::npos) {
    if (buffer.size() > kMaxHeadBytes) return bad(431, "request head over 16 KiB");
    return {};
  }
  if (head_end > kMaxHeadBytes) return bad(431, "request head over 16 KiB");
  std::string_view head = buffer.substr(0, head_end);

  RequestParse p;
  HttpRequest& r = p.request;
  const std::size_t line_end = head.find("\r\n");
  const std::string_view line = head.substr(0, line_end);
  head = line_end == std::string_view::npos ? std::string_view{} : head.substr(line_end + 2);

  const std::size_t sp1 = line.find(' ');
  const std::size_t sp2 = sp1 == std::string_view::npos ? sp1 : line.find(' ', sp1 + 1);
  if (sp2 == std::string_view::npos) return bad(400, "malformed request line");
  r.method = std::string(line.substr(0, sp1));
  const std::string_view target = line.substr(sp1 + 1, sp2 - sp1 - 1);
  const std::string_view version = line.substr(sp2 + 1);
  if (version != "HTTP/1.1" && version != "HTTP/1.0") return bad(505, "HTTP/1.0 or 1.1 only");
  if (target.empty() || target.front() != '/') return bad(400, "request target must be a path");
  const std::size_t question = target.find('?');
  r.path = percent_decode(target.substr(0, question), false);
  if (question != std::string_view::npos) r.query = parse_query(target.substr(question + 1));

  while (!head.empty()) {
    const std::size_t end = head.find("\r\n");
    const std::string_view field = head.substr(0, end);
    head = end == std::string_view::npos ? std::string_view{} : head.substr(end + 2);
    const std::size_t colon = field.find(':');
    if (colon == std::string_view::npos || colon == 0) return bad(400, "malformed header line");
    const std::string name = lower(trim(field.substr(0, colon)));
    const std::string value(trim(field.substr(colon + 1)));
    // Two lengths that differ would let a proxy and this server read different requests.
    if (name == "content-length" && r.has_header(name) && r.header(name) != value)
      return bad(400, "Content-Length given twice, differently");
    r.headers[name] = value;
  }

  const std::string connection = lower(r.header("connection"));
  r.keep_alive = version == "HTTP/1.1" ? connection != "close" : connection == "keep-alive";
  if (r.has_header("transfer-encoding")) return bad(411, "chunked request bodies are not read");

  std::size_t length = 0;
  if (const std::string& value = r.header("content-length"); !value.empty()) {
    const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), length);
    if (error != std::errc{} || end != value.data() + value.size())
      return bad(400, "Content-Length: not a number");
    if (length > kMaxBodyBytes) return bad(413, "request body over 64 KiB");
  }
  const std::size_t body_start = head_end + 4;
  if (buffer.size() < body_start + length) {
    RequestParse waiting;
    waiting.expects_continue = lower(r.header("expect")) == "100-continue";
    return waiting;
  }
  r.body = std::string(buffer.substr(body_start, length));
  p.outcome = RequestParse::Outcome::kComplete;
  p.consumed = skipped + body_start + length;
  return p;
}

}  // namespace hotbed::server
