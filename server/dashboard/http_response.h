#pragma once
// An HTTP/1.1 response of the dashboard's listener (http_listener.h), and its bytes on the
// wire: a whole response with Content-Length, or the head of an open-ended one (an event
// stream) whose body follows in chunks (Transfer-Encoding: chunked, RFC 9112 §7.1).

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hotbed::server {

struct HttpResponse {
  int status = 200;
  std::string content_type = "text/plain; charset=utf-8";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;  ///< beyond Content-*

  void set_header(std::string name, std::string value);
  void set_content(std::string content, std::string type);
};

/// {"error": message} as JSON with `status`, and Retry-After when `retry_after_s` > 0: every
/// refusal of the dashboard, the listener's and the routes'.
HttpResponse json_error_response(int status, const std::string& message, int retry_after_s = 0);

/// "OK", "Not Found", … ("" for a code it does not know).
std::string_view reason_phrase(int status);

/// The whole response; "Connection: close" unless `keep_alive`; the head alone (its
/// Content-Length still the body's) for a HEAD request.
std::string serialize_response(const HttpResponse& response, bool keep_alive,
                               bool head_only = false);

/// The head of a chunked response with `response`'s status, type and headers (its body unused).
std::string serialize_stream_head(const HttpResponse& response);

/// One chunk of a chunked body ("" gives nothing: the empty chunk would end the body).
std::string http_chunk(std::string_view data);

/// The chunk that ends a chunked body.
inline constexpr std::string_view kLastChunk = "0\r\n\r\n";

}  // namespace hotbed::server
