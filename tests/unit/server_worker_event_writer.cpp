// EventWriter: events emitted by the engine thread are stored in order with seqs 1, 2, 3, …,
// each published on the hub with its payload; flush() returns only when all are stored; the
// newest progress update wins; the destructor stores what is still queued.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "server/store/job_store.h"
#include "server/stream/stream_hub.h"
#include "server/worker/event_writer.h"
#include "temp_store.h"

using namespace hotbed::server;

namespace {

struct Fixture {
  hotbed::test_support::TempStore store{"hotbed-event-writer"};
  std::string id;

  Fixture() {
    id = store->submit({"", "alice", "job", {}, "{}", {}})->id;
    auto claimed = store->next_queued();
    EXPECT_TRUE(claimed.ok() && claimed->has_value());
  }
};

}  // namespace

TEST(EventWriter, StoresEveryEventInOrderAndPublishesItWithItsPayload) {
  Fixture f;
  StreamHub hub;
  std::vector<std::string> errors;
  {
    EventWriter writer(*f.store, hub, f.id, [&](const std::string& e) { errors.push_back(e); });
    for (int k = 0; k < 200; ++k)
      writer.emit(k % 2 ? "frame" : "log", "event " + std::to_string(k));
    writer.flush();
    EXPECT_EQ(hub.latest(f.id), 200);  // flush returned: all stored and announced
    auto stored = f.store->events(f.id, 1, 1000);
    ASSERT_TRUE(stored.ok());
    ASSERT_EQ(stored->size(), 200u);
    for (int k = 0; k < 200; ++k) {
      EXPECT_EQ((*stored)[k].seq, k + 1);
      EXPECT_EQ((*stored)[k].payload, "event " + std::to_string(k));
    }
    auto live = hub.recent(f.id, 150, 1000);
    ASSERT_TRUE(live);
    ASSERT_EQ(live->size(), 51u);
    EXPECT_EQ(live->front().payload, "event 149");
    EXPECT_EQ(live->front().kind, "frame");  // k = 149 is odd
    writer.emit("frame", "after the flush");
  }  // the destructor stores the last one
  EXPECT_EQ(f.store->events(f.id, 201, 10)->at(0).payload, "after the flush");
  EXPECT_TRUE(errors.empty());
}

TEST(EventWriter, KeepsTheNewestProgressAndReportsStoreFailures) {
  Fixture f;
  StreamHub hub;
  std::vector<std::string> errors;
  EventWriter writer(*f.store, hub, f.id, [&](const std::string& e) { errors.push_back(e); });
  for (std::int64_t step = 1; step <= 50; ++step) writer.progress({step, 100, 1e-3 * step, 0.1});
  writer.flush();
  EXPECT_EQ(f.store->get("alice", f.id)->progress.step, 50);
  ASSERT_TRUE(f.store->transition(f.id, JobState::kRunning, JobState::kSucceeded, "done").ok());
  writer.progress({60, 100, 0.06, 0.1});  // refused: the job is no longer RUNNING
  writer.flush();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("progress not stored"), std::string::npos) << errors[0];
  EXPECT_EQ(f.store->get("alice", f.id)->progress.step, 50);
}
