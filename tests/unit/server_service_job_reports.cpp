// JobReportService: what a remote worker's reports do to the store. A wrong token or an
// earlier attempt is refused and stores nothing; events, progress and the outcome are stored
// in that order, once, however often they are sent; an outcome whose events are still missing
// waits; STOPPED ends a cancelled job CANCELLED and leaves any other RUNNING for a new attempt.

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "hotbed/core/sha256.h"
#include "server/service/job_report_service.h"
#include "temp_store.h"

namespace hotbed::server {
namespace {

class JobReportsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    service_ =
        std::make_unique<JobReportService>(*store_, hub_, [this](double t) { throughput_ = t; });
    auto job = store_->submit(SubmitSpec{"", "alice", "job", {}, R"({"name": "x"})", {}});
    ASSERT_TRUE(job.ok());
    id_ = job->id;
    auto claimed = store_->next_queued();
    ASSERT_TRUE(claimed.ok() && claimed->has_value());
    ASSERT_TRUE(store_->place(id_, "77", sha256_hex(kToken)).ok());
  }

  v1::ReportRequest request(int first_seq, int count) const {
    v1::ReportRequest r;
    r.set_job_id(id_);
    r.set_attempt(1);
    r.set_token(kToken);
    r.set_node("node07");
    if (count > 0) r.set_first_seq(first_seq);
    for (int i = 0; i < count; ++i) {
      v1::JobEvent event;
      event.mutable_log_line()->set_text("line " + std::to_string(first_seq + i));
      auto* e = r.add_events();
      e->set_kind("log");
      e->set_job_event(event.SerializeAsString());
    }
    return r;
  }

  grpc::Status report(const v1::ReportRequest& r, v1::ReportReply& reply) {
    return service_->Report(nullptr, &r, &reply);
  }

  std::size_t stored() { return store_->events(id_, 1, 1000)->size(); }
  JobRecord job() { return *store_->find(id_); }

  static constexpr const char* kToken = "t0ken";
  test_support::TempStore store_{"hotbed-reports"};
  StreamHub hub_;
  std::unique_ptr<JobReportService> service_;
  std::string id_;
  double throughput_ = 0.0;
};

TEST_F(JobReportsTest, AWrongTokenOrAnEarlierAttemptIsRefusedAndStoresNothing) {
  v1::ReportReply reply;
  v1::ReportRequest wrong = request(1, 2);
  wrong.set_token("guess");
  EXPECT_EQ(report(wrong, reply).error_code(), grpc::StatusCode::PERMISSION_DENIED);
  v1::ReportRequest earlier = request(1, 2);
  earlier.set_attempt(0);
  EXPECT_EQ(report(earlier, reply).error_code(), grpc::StatusCode::PERMISSION_DENIED);
  v1::ReportRequest unknown = request(1, 2);
  unknown.set_job_id("j-0000000000000000");
  EXPECT_EQ(report(unknown, reply).error_code(), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_EQ(stored(), 0u);
}

TEST_F(JobReportsTest, EventsProgressAndOutcomeAreStoredOnceHoweverOftenSent) {
  v1::ReportReply reply;
  v1::ReportRequest first = request(1, 3);
  first.mutable_progress()->set_step(300);
  first.mutable_progress()->set_total_steps(1000);
  ASSERT_TRUE(report(first, reply).ok());
  EXPECT_EQ(reply.acknowledged_seq(), 3);
  EXPECT_FALSE(reply.stop_requested());
  EXPECT_EQ(job().progress.step, 300);
  EXPECT_EQ(job().placement.node, "node07");
  EXPECT_EQ(hub_.latest(id_), 3);

  // The last batch with the outcome, sent twice (the first reply was lost).
  v1::ReportRequest last = request(3, 2);
  last.set_outcome(v1::WORKER_OUTCOME_SUCCEEDED);
  last.set_outcome_message("finished at t = 0.1 s after 1000 steps");
  last.set_outcome_seq(5);
  last.set_wall_seconds(2.0);
  last.set_particle_steps(600000);
  for (int i = 0; i < 2; ++i) {
    v1::ReportReply r;
    ASSERT_TRUE(report(last, r).ok());
    EXPECT_EQ(r.acknowledged_seq(), 4);
    EXPECT_TRUE(r.outcome_recorded());
  }
  EXPECT_EQ(job().state, JobState::kSucceeded);
  EXPECT_EQ(job().message, "finished at t = 0.1 s after 1000 steps");
  EXPECT_DOUBLE_EQ(throughput_, 300000.0);
  const auto events = *store_->events(id_, 1, 100);
  ASSERT_EQ(events.size(), 5u) << "four lines and the state change, none twice";
  EXPECT_EQ(events.back().kind, "state");
  EXPECT_TRUE(hub_.closed(id_));
}

TEST_F(JobReportsTest, AnOutcomeWaitsForTheEventsBeforeIt) {
  v1::ReportReply reply;
  v1::ReportRequest early = request(1, 1);
  early.set_outcome(v1::WORKER_OUTCOME_FAILED);
  early.set_outcome_message("error: x");
  early.set_outcome_seq(4);  // events 2 and 3 have not arrived
  ASSERT_TRUE(report(early, reply).ok());
  EXPECT_FALSE(reply.outcome_recorded());
  EXPECT_EQ(job().state, JobState::kRunning);
  v1::ReportRequest gap = request(3, 1);
  EXPECT_EQ(report(gap, reply).error_code(), grpc::StatusCode::FAILED_PRECONDITION);
}

TEST_F(JobReportsTest, StoppedEndsACancelledJobAndLeavesAnyOtherRunning) {
  v1::ReportReply reply;
  v1::ReportRequest stopped = request(1, 0);
  stopped.set_outcome(v1::WORKER_OUTCOME_STOPPED);
  stopped.set_outcome_message("SIGUSR1 at t = 0.05 s, checkpoint written");
  stopped.set_outcome_seq(1);
  ASSERT_TRUE(report(stopped, reply).ok());
  EXPECT_TRUE(reply.outcome_recorded());
  EXPECT_EQ(job().state, JobState::kRunning) << "the executor starts a new attempt";
  ASSERT_TRUE(store_->cancel("alice", id_, "cancelled by alice").ok());
  v1::ReportReply asked;
  ASSERT_TRUE(report(request(1, 0), asked).ok());
  EXPECT_TRUE(asked.stop_requested());
  ASSERT_TRUE(report(stopped, reply).ok());
  EXPECT_EQ(job().state, JobState::kCancelled);
  EXPECT_EQ(job().message, "cancelled by alice");
}

}  // namespace
}  // namespace hotbed::server
