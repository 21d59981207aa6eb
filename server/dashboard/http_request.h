#pragma once
// An HTTP/1.1 request as the dashboard's listener reads it (http_listener.h): the request line,
// the headers, a body of Content-Length bytes. What the dashboard never needs is refused
// rather than half-supported: chunked request bodies (411), heads over kMaxHeadBytes (431),
// bodies over kMaxBodyBytes (413).

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hotbed::server {

struct HttpRequest {
  std::string method;                          ///< "GET", "POST", …
  std::string path;                            ///< without the query, percent-decoded
  std::map<std::string, std::string> query;    ///< ?a=1&b=2, percent-decoded
  std::map<std::string, std::string> headers;  ///< names lower-cased
  std::string body;
  std::string peer;                  ///< the client's address ("127.0.0.1"), for login backoff
  std::vector<std::string> matches;  ///< the route's regex groups; [0] the whole path
  bool keep_alive = true;            ///< HTTP/1.1 unless "Connection: close" (or HTTP/1.0)

  /// A header's value ("" if absent); `name` in lower case.
  const std::string& header(const std::string& name) const;
  bool has_header(const std::string& name) const { return headers.count(name) > 0; }
  /// A query parameter or a form field of an application/x-www-form-urlencoded body.
  std::optional<std::string> param(const std::string& name) const;
};

/// What reading a request from the start of a buffer gave.
struct RequestParse {
  enum class Outcome { kIncomplete, kComplete, kBad } outcome = Outcome::kIncomplete;
  HttpRequest request;       ///< when kComplete
  std::size_t consumed = 0;  ///< bytes of the buffer the request took, when kComplete
  int status = 0;            ///< when kBad: 400, 411, 413, 431 or 505
  /// kIncomplete: the head is whole, asks "Expect: 100-continue", and its body is to come.
  bool expects_continue = false;
  std::string reason;  ///< when kBad: what was wrong, for the error body
};

inline constexpr std::size_t kMaxHeadBytes = 16 * 1024;
inline constexpr std::size_t kMaxBodyBytes = 64 * 1024;

/// Reads one request from the start of `buffer` (which may hold less, or more: pipelining).
/// Empty lines before the request line are skipped (RFC 9112 §2.2).
RequestParse parse_request(std::string_view buffer);

/// "%41b+c" → "Ab c" (a '+' is a space only where `plus_is_space`, as in queries and forms).
std::string percent_decode(std::string_view text, bool plus_is_space);

/// "a=1&b=%20" → {a: "1", b: " "}.
std::map<std::string, std::string> parse_query(std::string_view query);

}  // namespace hotbed::server
