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
