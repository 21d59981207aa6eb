// The dashboard listener's request reader: a request split anywhere is incomplete until its
// last byte, two pipelined requests are read one at a time, and what the dashboard never
// serves is refused with the status that says why.

#include <gtest/gtest.h>

#include <string>

#include "server/dashboard/http_request.h"

namespace hotbed::server {
namespace {

using Outcome = RequestParse::Outcome;

TEST(HttpRequest, IsIncompleteUntilItsLastByteWhereverItIsSplit) {
  const std::string wire =
      "POST /api/login?next=%2Fjobs HTTP/1.1\r\nHost: x\r\nContent-Length: 16\r\n"
      "Content-Type: application/json\r\n\r\n{\"token\": \"abc\"}";
  for (std::size_t cut = 0; cut < wire.size(); ++cut)
    EXPECT_EQ(parse_request(wire.substr(0, cut)).outcome, Outcome::kIncomplete) << cut;
  const RequestParse whole = parse_request(wire);
  ASSERT_EQ(whole.outcome, Outcome::kComplete);
  EXPECT_EQ(whole.consumed, wire.size());
  EXPECT_EQ(whole.request.method, "POST");
  EXPECT_EQ(whole.request.path, "/api/login");
  EXPECT_EQ(whole.request.query.at("next"), "/jobs");
  EXPECT_EQ(whole.request.header("content-type"), "application/json");
  EXPECT_EQ(whole.request.body, "{\"token\": \"abc\"}");
  EXPECT_TRUE(whole.request.keep_alive);
}

TEST(HttpRequest, ReadsPipelinedRequestsOneAtATime) {
  const std::string first = "GET /metrics HTTP/1.1\r\nAuthorization: Bearer t\r\n\r\n";
  const std::string second = "GET /api/jobs HTTP/1.1\r\nConnection: close\r\n\r\n";
  const RequestParse a = parse_request(first + second);
  ASSERT_EQ(a.outcome, Outcome::kComplete);
  EXPECT_EQ(a.consumed, first.size());
  EXPECT_EQ(a.request.header("authorization"), "Bearer t");
  const RequestParse b = parse_request(second);
  ASSERT_EQ(b.outcome, Outcome::kComplete);
  EXPECT_EQ(b.request.path, "/api/jobs");
  EXPECT_FALSE(b.request.keep_alive);
}

TEST(HttpRequest, RefusesWhatTheDashboardDoesNotServe) {
  EXPECT_EQ(parse_request("GET /\r\n\r\n").status, 400);
  EXPECT_EQ(parse_request("GET / HTTP/2.0\r\n\r\n").status, 505);
  EXPECT_EQ(parse_request("GET http://x/ HTTP/1.1\r\n\r\n").status, 400);
  EXPECT_EQ(parse_request("POST / HTTP/1.1\r\nTransfer-Encoding: chunked\r\n\r\n").status, 411);
  EXPECT_EQ(parse_request("POST / HTTP/1.1\r\nContent-Length: 99999999\r\n\r\n").status, 413);
  EXPECT_EQ(parse_request("POST / HTTP/1.1\r\nContent-Length: 1x\r\n\r\n").status, 400);
  EXPECT_EQ(parse_request("GET / HTTP/1.1\r\nX: " + std::string(kMaxHeadBytes, 'a')).status, 431);
  EXPECT_EQ(parse_request("GET / HTTP/1.1\r\nno colon\r\n\r\n").status, 400);
}

TEST(HttpRequest, SkipsEmptyLinesBeforeARequestAndAsksForTheBodyWhenTold) {
  const std::string wire = "\r\n\r\nGET /metrics HTTP/1.1\r\n\r\n";
  const RequestParse after_crlf = parse_request(wire);
  ASSERT_EQ(after_crlf.outcome, Outcome::kComplete);
  EXPECT_EQ(after_crlf.consumed, wire.size());
  EXPECT_EQ(after_crlf.request.path, "/metrics");

  const std::string head =
      "POST /api/login HTTP/1.1\r\nExpect: 100-Continue\r\nContent-Length: 5\r\n\r\n";
  const RequestParse waiting = parse_request(head);
  EXPECT_EQ(waiting.outcome, Outcome::kIncomplete);
  EXPECT_TRUE(waiting.expects_continue);
  EXPECT_FALSE(parse_request(head.substr(0, 20)).expects_continue);  // head not whole yet
  EXPECT_EQ(parse_request(head + "abcde").outcome, Outcome::kComplete);

  // Two different lengths: refused, as a proxy might have read the other one.
  EXPECT_EQ(
      parse_request("POST / HTTP/1.1\r\nContent-Length: 1\r\nContent-Length: 2\r\n\r\nab").status,
      400);
  EXPECT_EQ(
      parse_request("POST / HTTP/1.1\r\nContent-Length: 2\r\nContent-Length: 2\r\n\r\nab").outcome,
      Outcome::kComplete);
}

TEST(HttpRequest, DecodesPercentsAndPlusesWhereTheyMeanSomething) {
  EXPECT_EQ(percent_decode("a%20b+c%2", true), "a b c%2");
  EXPECT_EQ(percent_decode("a+b", false), "a+b");
  const auto q = parse_query("from=3&empty=&flag&x=%41");
  EXPECT_EQ(q.at("from"), "3");
  EXPECT_EQ(q.at("empty"), "");
  EXPECT_EQ(q.at("flag"), "");
  EXPECT_EQ(q.at("x"), "A");
  HttpRequest form;
  form.headers["content-type"] = "application/x-www-form-urlencoded";
  form.body = "token=s%3Dcret";
  EXPECT_EQ(form.param("token"), "s=cret");
}

}  // namespace
}  // namespace hotbed::server
