// JobEventStream, the dashboard's Server-Sent Events of one job: every event once, in order,
// then "end". The store marks a job terminal a moment before its last state change is stored,
// so a stream that finds the job terminal and nothing new must wait for that event, not end
// without it (a browser would show the job RUNNING for ever).

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <string>
#include <thread>

#include "server/dashboard/job_event_stream.h"
#include "server/events/event_kinds.h"
#include "server/events/job_transition.h"
#include "temp_store.h"

namespace hotbed::server {
namespace {

using std::chrono::steady_clock;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class JobEventStreamTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto job = store_->submit(SubmitSpec{"", "alice", "job", {}, R"({"name": "x"})", {}});
    ASSERT_TRUE(job.ok());
    id_ = job->id;
    auto claimed = store_->next_queued();  // QUEUED → RUNNING
    ASSERT_TRUE(claimed.ok() && claimed->has_value());
  }

  void log(const std::string& text) {
    v1::JobEvent event;
    event.mutable_log_line()->set_text(text);
    auto seq = store_->append_event(id_, std::string(kLogEventKind), event.SerializeAsString());
    ASSERT_TRUE(seq.ok());
    hub_.publish(id_, *seq);
  }

  /// The next chunk with something in it, as the listener would send it: polled at once, then
  /// on the source's news or at its poll_again_at; nullopt at the end.
  std::optional<std::string> next(JobEventStream& stream) {
    stream.on_news([this] {
      std::lock_guard lock(mutex_);
      news_ = true;
      changed_.notify_all();
    });
    for (;;) {
      {
        std::lock_guard lock(mutex_);
        news_ = false;
      }
      auto polled = stream.poll();
      if (!polled.data) return std::nullopt;
      if (!polled.data->empty()) return polled.data;
      std::unique_lock lock(mutex_);
      changed_.wait_until(lock, polled.poll_again_at, [this] { return news_; });
    }
  }

  /// Every chunk until the stream ends.
  std::string drain(JobEventStream& stream) {
    std::string all;
    while (auto chunk = next(stream)) all += *chunk;
    return all;
  }

  test_support::TempStore store_{"hotbed-sse"};
  StreamHub hub_;
  std::string id_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool news_ = false;
};

TEST_F(JobEventStreamTest, TheLastStateChangeStoredAfterTheTransitionIsStillSent) {
  log("line 1");
  JobEventStream stream(*store_, hub_, id_, 1);
  auto first = next(stream);
  ASSERT_TRUE(first);
  EXPECT_EQ(count(*first, "event: log"), 1);

  // The transition lands in the store; its event comes 300 ms later.
  ASSERT_TRUE(store_->transition(id_, JobState::kRunning, JobState::kSucceeded, "done").ok());
  std::thread writer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    record_state_event(*store_, hub_, id_, JobState::kRunning, JobState::kSucceeded, "done");
  });
  const std::string rest = drain(stream);
  writer.join();
  EXPECT_EQ(count(rest, "event: state"), 1) << rest;
  EXPECT_NE(rest.find("JOB_STATE_SUCCEEDED"), std::string::npos) << rest;
  EXPECT_EQ(count(rest, "event: end"), 1) << rest;
  EXPECT_LT(rest.find("event: state"), rest.find("event: end")) << rest;
}

TEST_F(JobEventStreamTest, AJobThatEndedBeforeTheServerStartedEndsAfterItsEvents) {
  log("line 1");
  ASSERT_TRUE(store_->transition(id_, JobState::kRunning, JobState::kSucceeded, "done").ok());
  record_state_event(*store_, hub_, id_, JobState::kRunning, JobState::kSucceeded, "done");
  StreamHub fresh;  // this server's hub has never seen the job

  JobEventStream all(*store_, fresh, id_, 1);
  const std::string events = drain(all);
  EXPECT_EQ(count(events, "event: log"), 1) << events;
  EXPECT_EQ(count(events, "event: state"), 1) << events;
  EXPECT_EQ(count(events, "event: end"), 1) << events;

  // A browser that reconnects after the last event gets the end, after the grace at most.
  const auto start = steady_clock::now();
  JobEventStream after(*store_, fresh, id_, 3);
  const std::string tail = drain(after);
  EXPECT_EQ(tail, "event: end\ndata: {}\n\n");
  EXPECT_LT(steady_clock::now() - start, kTerminalEventGrace + std::chrono::seconds(2));
}

TEST_F(JobEventStreamTest, ADeletedJobEndsTheStreamAtOnce) {
  log("line 1");
  JobEventStream stream(*store_, hub_, id_, 2);
  ASSERT_TRUE(store_->transition(id_, JobState::kRunning, JobState::kFailed, "x").ok());
  ASSERT_TRUE(store_->remove("alice", id_).ok());
  const auto start = steady_clock::now();
  EXPECT_FALSE(next(stream));
  EXPECT_LT(steady_clock::now() - start, kTerminalEventGrace);
}

}  // namespace
}  // namespace hotbed::server
