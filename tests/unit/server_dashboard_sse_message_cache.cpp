// The shared SSE messages of the dashboard's streams: one message per event, found again by
// every stream of the job; the oldest events of a job and the stalest jobs make room.

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "server/dashboard/sse_message_cache.h"

namespace hotbed::server {
namespace {

std::shared_ptr<const SseMessageCache::Message> message(const std::string& text) {
  return std::make_shared<const SseMessageCache::Message>(SseMessageCache::Message{text, false});
}

TEST(SseMessageCache, GivesEveryStreamTheOneMessageOfAnEvent) {
  SseMessageCache cache;
  EXPECT_EQ(cache.find("j-1", 1), nullptr);
  const auto made = message("id: 1\n\n");
  cache.put("j-1", 1, made);
  EXPECT_EQ(cache.find("j-1", 1), made);  // the same object, not a copy
  EXPECT_EQ(cache.find("j-1", 2), nullptr);
  EXPECT_EQ(cache.find("j-2", 1), nullptr);  // another job's seq 1 is another event
}

TEST(SseMessageCache, DropsTheOldestEventsAndTheStalestJobs) {
  SseMessageCache cache;
  for (std::int64_t seq = 1; seq <= static_cast<std::int64_t>(SseMessageCache::kPerJob) + 1; ++seq)
    cache.put("j-busy", seq, message(std::to_string(seq)));
  EXPECT_EQ(cache.find("j-busy", 1), nullptr);
  EXPECT_NE(cache.find("j-busy", 2), nullptr);

  cache.put("j-stale", 1, message("old"));
  for (std::size_t n = 0; n < SseMessageCache::kJobs; ++n) {
    cache.put("j-" + std::to_string(n), 1, message("x"));
    EXPECT_NE(cache.find("j-busy", 2), nullptr);  // streamed all along: kept
  }
  EXPECT_EQ(cache.find("j-stale", 1), nullptr);
}

}  // namespace
}  // namespace hotbed::server
