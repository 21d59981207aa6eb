// The job state machine (names, terminal states, legal transitions) and the cancel registry.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "server/queue/cancel_registry.h"
#include "server/queue/job_state.h"
#include "server/store/store_error.h"

namespace hotbed::server {
namespace {

using S = JobState;

TEST(JobState, NamesAreTheProtoSpellingsAndParseBack) {
  EXPECT_EQ(job_state_name(S::kQueued), "QUEUED");
  EXPECT_EQ(job_state_name(S::kRunning), "RUNNING");
  EXPECT_EQ(job_state_name(S::kSucceeded), "SUCCEEDED");
  EXPECT_EQ(job_state_name(S::kFailed), "FAILED");
  EXPECT_EQ(job_state_name(S::kCancelled), "CANCELLED");
  for (const S s : kAllJobStates) EXPECT_EQ(parse_job_state(job_state_name(s)), s);
  EXPECT_EQ(parse_job_state("queued"), std::nullopt);
  EXPECT_EQ(parse_job_state(""), std::nullopt);
  EXPECT_EQ(parse_job_state("CANCELED"), std::nullopt);
}

TEST(JobState, TerminalStates) {
  EXPECT_FALSE(is_terminal(S::kQueued));
  EXPECT_FALSE(is_terminal(S::kRunning));
  EXPECT_TRUE(is_terminal(S::kSucceeded));
  EXPECT_TRUE(is_terminal(S::kFailed));
  EXPECT_TRUE(is_terminal(S::kCancelled));
}

TEST(JobState, ExactlyTheLegalTransitionsAreAllowed) {
  const std::vector<std::pair<S, S>> legal = {{S::kQueued, S::kRunning},
                                              {S::kQueued, S::kCancelled},
                                              {S::kRunning, S::kSucceeded},
                                              {S::kRunning, S::kFailed},
                                              {S::kRunning, S::kCancelled}};
  int allowed_count = 0;
  for (const S from : kAllJobStates) {
    for (const S to : kAllJobStates) {
      const bool expected =
          std::find(legal.begin(), legal.end(), std::pair{from, to}) != legal.end();
      EXPECT_EQ(allowed(from, to), expected)
          << job_state_name(from) << " -> " << job_state_name(to);
      allowed_count += allowed(from, to);
    }
  }
  EXPECT_EQ(allowed_count, 5);
  // Crash recovery only, never a normal transition.
  EXPECT_FALSE(allowed(S::kRunning, S::kQueued));
}

TEST(StoreError, CodesAreGrpcSpellings) {
  EXPECT_EQ(error_code_name(ErrorCode::kInvalidArgument), "INVALID_ARGUMENT");
  EXPECT_EQ(error_code_name(ErrorCode::kNotFound), "NOT_FOUND");
  EXPECT_EQ(error_code_name(ErrorCode::kAlreadyExists), "ALREADY_EXISTS");
  EXPECT_EQ(error_code_name(ErrorCode::kFailedPrecondition), "FAILED_PRECONDITION");
  EXPECT_EQ(error_code_name(ErrorCode::kInternal), "INTERNAL");
  const StoreError e{ErrorCode::kInvalidArgument, "bad", {{"owner", "must not be empty"}}};
  EXPECT_EQ(e.to_string(), "INVALID_ARGUMENT: bad\n  owner: must not be empty");
  EXPECT_EQ(e.to_error().fields.size(), 1u);
}

TEST(CancelRegistry, RequestStopReachesTheTokenOfThatJobOnly) {
  CancelRegistry r;
  const std::stop_token a = r.add("j-a");
  const std::stop_token b = r.add("j-b");
  EXPECT_EQ(r.size(), 2u);
  EXPECT_TRUE(r.contains("j-a"));
  EXPECT_TRUE(r.request_stop("j-a"));
  EXPECT_TRUE(a.stop_requested());
  EXPECT_FALSE(b.stop_requested());
  EXPECT_TRUE(r.stop_requested("j-a"));
  EXPECT_FALSE(r.stop_requested("j-b"));
  EXPECT_FALSE(r.request_stop("j-unknown"));
  EXPECT_FALSE(r.stop_requested("j-unknown"));
}

TEST(CancelRegistry, AddingTwiceKeepsOneSource) {
  CancelRegistry r;
  const std::stop_token first = r.add("j-a");
  const std::stop_token second = r.add("j-a");
  EXPECT_EQ(r.size(), 1u);
  r.request_stop("j-a");
  EXPECT_TRUE(first.stop_requested());
  EXPECT_TRUE(second.stop_requested());
}

TEST(CancelRegistry, RemoveForgetsAndStopAllReachesEveryone) {
  CancelRegistry r;
  const std::stop_token a = r.add("j-a");
  const std::stop_token b = r.add("j-b");
  r.remove("j-a");
  EXPECT_FALSE(r.contains("j-a"));
  EXPECT_FALSE(r.request_stop("j-a"));
  // The worker's token stays valid after removal; it just can no longer be stopped from here.
  EXPECT_FALSE(a.stop_requested());
  EXPECT_EQ(r.request_stop_all(), 1u);
  EXPECT_TRUE(b.stop_requested());
  // A fresh add after removal is a fresh source.
  r.remove("j-b");
  EXPECT_FALSE(r.add("j-b").stop_requested());
}

TEST(CancelRegistry, StopsWorkersOnOtherThreads) {
  CancelRegistry r;
  constexpr int kWorkers = 8;
  std::atomic<int> stopped = 0;
  std::vector<std::jthread> workers;
  for (int i = 0; i < kWorkers; ++i) {
    const std::string id = "j-" + std::to_string(i);
    const std::stop_token token = r.add(id);
    workers.emplace_back([token, &stopped] {
      // A stand-in for sim::run polling its token between steps.
      while (!token.stop_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      ++stopped;
    });
  }
  // Cancel from several threads at once while others add and remove unrelated jobs.
  std::vector<std::jthread> cancellers;
  for (int i = 0; i < kWorkers; ++i) {
    cancellers.emplace_back([&r, i] {
      const std::string other = "j-other-" + std::to_string(i);
      r.add(other);
      EXPECT_TRUE(r.request_stop("j-" + std::to_string(i)));
      r.remove(other);
    });
  }
  cancellers.clear();
  workers.clear();
  EXPECT_EQ(stopped.load(), kWorkers);
  EXPECT_EQ(r.size(), static_cast<std::size_t>(kWorkers));
}

}  // namespace
}  // namespace hotbed::server
