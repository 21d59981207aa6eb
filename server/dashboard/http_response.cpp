#include "server/dashboard/http_response.h"

#include <cstdio>

#include "hotbed/core/json_quote.h"

namespace hotbed::server {

namespace {

std::string status_line_and_headers(const HttpResponse& response) {
  std::string out = "HTTP/1.1 " + std::to_string(response.status) + " ";
  out += reason_phrase(response.status);
  out += "\r\nContent-Type: " + response.content_type + "\r\n";
  for (const auto& [name, value] : response.headers) out += name + ": " + value + "\r\n";
  return out;
}

}  // namespace

void HttpResponse::set_header(std::string name, std::string value) {
  for (auto& [n, v] : headers)
    if (n == name) {
      v = std::move(value);
      return;
    }
  headers.emplace_back(std::move(name), std::move(value));
}

void HttpResponse::set_content(std::string content, std::string type) {
  body = std::move(content);
  content_type = std::move(type);
}

HttpResponse json_error_response(int status, const std::string& message, int retry_after_s) {
  HttpResponse response;
  response.status = status;
  response.set_content("{\"error\": " + json_quote(message) + "}", "application/json");
  if (retry_after_s > 0) response.set_header("Retry-After", std::to_string(retry_after_s));
  return response;
}

std::string_view reason_phrase(int status) {
  switch (status) {
    case 200:
      return "OK";
    case 204:
      return "No Content";
    case 400:
      return "Bad Request";
    case 401:
      return "Unauthorized";
    case 404:
      return "Not Found";
    case 405:
      return "Method Not Allowed";
    case 408:
      return "Request Timeout";
    case 411:
      return "Length Required";
    case 413:
      return "Content Too Large";
    case 429:
      return "Too Many Requests";
    case 431:
      return "Request Header Fields Too Large";
    case 500:
      return "Internal Server Error";
    case 503:
      return "Service Unavailable";
    case 505:
      return "HTTP Version Not Supported";
    default:
      return "";
  }
}

std::string serialize_response(const HttpResponse& response, bool keep_alive, bool head_only) {
  std::string out = status_line_and_headers(response);
  out += "Content-Length: " + std::to_string(response.body.size()) + "\r\n";
  out += keep_alive ? "Connection: keep-alive\r\n\r\n" : "Connection: close\r\n\r\n";
  return head_only ? out : out + response.body;
}

std::string serialize_stream_head(const HttpResponse& response) {
  return status_line_and_headers(response) + "Transfer-Encoding: chunked\r\n\r\n";
}

std::string http_chunk(std::string_view data) {
  if (data.empty()) return {};
  char size[20];
  const int n = std::snprintf(size, sizeof size, "%zx\r\n", data.size());
  std::string out(size, static_cast<std::size_t>(n));
  out += data;
  return out + "\r\n";
}

}  // namespace hotbed::server
