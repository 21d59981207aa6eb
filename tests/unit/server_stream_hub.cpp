// StreamHub: listeners hear every publish with the latest seq, and the close.
#include <gtest/gtest.h>

#include <vector>

#include "server/stream/stream_hub.h"

using hotbed::server::StreamHub;

TEST(StreamHub, FansOutToEveryListenerUntilClosed) {
  StreamHub hub;
  std::vector<std::int64_t> a, b;
  bool closed_seen = false;
  const auto ta = hub.subscribe("j1", [&](std::int64_t seq, bool) { a.push_back(seq); });
  hub.subscribe("j1", [&](std::int64_t seq, bool closed) {
    b.push_back(seq);
    closed_seen = closed;
  });
  hub.publish("j1", 1);
  hub.publish("j1", 2);
  hub.publish("j2", 9);  // another job: not heard
  hub.unsubscribe("j1", ta);
  hub.publish("j1", 3);
  hub.close("j1");
  EXPECT_EQ(a, (std::vector<std::int64_t>{1, 2}));
  EXPECT_EQ(b, (std::vector<std::int64_t>{1, 2, 3, 3}));
  EXPECT_TRUE(closed_seen);
  EXPECT_EQ(hub.latest("j1"), 3);
  EXPECT_TRUE(hub.closed("j1"));
  EXPECT_FALSE(hub.closed("j2"));
  EXPECT_EQ(hub.listeners("j1"), 1u);
}

TEST(StreamHub, AListenerMayUnsubscribeItself) {
  StreamHub hub;
  std::int64_t token = 0;
  int calls = 0;
  token = hub.subscribe("j", [&](std::int64_t, bool) {
    ++calls;
    hub.unsubscribe("j", token);
  });
  hub.publish("j", 1);
  hub.publish("j", 2);
  EXPECT_EQ(calls, 1);
}

namespace {

hotbed::server::JobEvent event(const std::string& job, std::int64_t seq) {
  return {job, seq, "frame", "payload " + std::to_string(seq), 1000 * seq};
}

std::vector<std::int64_t> seqs(const std::vector<hotbed::server::JobEvent>& events) {
  std::vector<std::int64_t> out;
  for (const auto& e : events) out.push_back(e.seq);
  return out;
}

}  // namespace

TEST(StreamHub, RecentEventsServeLiveWatchersFromMemory) {
  StreamHub hub;
  EXPECT_FALSE(hub.recent("j", 1, 10));  // nothing published: ask the store
  for (std::int64_t seq = 1; seq <= 5; ++seq) hub.publish(event("j", seq));
  auto from3 = hub.recent("j", 3, 10);
  ASSERT_TRUE(from3);
  EXPECT_EQ(seqs(*from3), (std::vector<std::int64_t>{3, 4, 5}));
  EXPECT_EQ((*from3)[0].payload, "payload 3");
  EXPECT_EQ(seqs(*hub.recent("j", 2, 2)), (std::vector<std::int64_t>{2, 3}));  // limit holds
  EXPECT_TRUE(hub.recent("j", 6, 10)->empty());  // caught up: nothing new, no store query
  EXPECT_EQ(hub.latest("j"), 5);
}

TEST(StreamHub, RecentEventsNeverHideAGap) {
  StreamHub hub;
  for (std::int64_t seq = 1; seq <= 3; ++seq) hub.publish(event("j", seq));
  hub.publish(event("j", 5));  // 4 was stored but not published here
  EXPECT_FALSE(hub.recent("j", 3, 10));
  EXPECT_EQ(seqs(*hub.recent("j", 5, 10)), (std::vector<std::int64_t>{5}));
  hub.publish("j", 6);  // announced without its payload: memory is behind the store
  EXPECT_FALSE(hub.recent("j", 6, 10));
}

TEST(StreamHub, OldEventsFallOutOfMemory) {
  StreamHub hub;
  const auto n = static_cast<std::int64_t>(StreamHub::kRecentEvents) + 10;
  for (std::int64_t seq = 1; seq <= n; ++seq) hub.publish(event("j", seq));
  EXPECT_FALSE(hub.recent("j", 10, 10));  // evicted: a late watcher reads the store
  EXPECT_EQ(seqs(*hub.recent("j", 11, 1)), (std::vector<std::int64_t>{11}));
}
