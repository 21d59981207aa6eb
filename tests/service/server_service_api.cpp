// SimulationService end to end in-process: a real gRPC server on a free 127.0.0.1 port with a
// temporary data directory, real stubs over a channel. A worker is simulated by appending
// events to the store and announcing them on the hub.
#include <google/protobuf/util/json_util.h>
#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <future>
#include <random>
#include <thread>

#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"
#include "hotbed/core/sha256.h"
#include "hotbed/v1/service.grpc.pb.h"
#include "server/service/job_convert.h"
#include "server/service/simulation_service.h"
#include "server/store/job_store.h"
#include "server/stream/stream_hub.h"
#include "temp_store.h"

using namespace hotbed;
using namespace hotbed::server;

namespace {

constexpr const char* kSmallCase = R"({
  "name": "small",
  "particles": { "source": "PARTICLE_SOURCE_RANDOM",
                 "species": [ { "count": 20, "diameter_m": 1.0e-3 } ] },
  "geometry": { "width_m": 0.02, "thickness_m": 0.001, "height_m": 0.04 },
  "gas": { "enabled": false }, "energy": { "enabled": false }, "bridges": { "enabled": false },
  "numerics": { "dem_time_step_s": 5e-7, "duration_s": 0.01 },
  "settling": { "enabled": true, "duration_s": 0.01 }
})";

v1::CaseSpec small_case(int count = 20) {
  v1::CaseSpec spec;
  EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(kSmallCase, &spec).ok());
  spec.mutable_particles()->mutable_species(0)->set_count(count);
  return spec;
}

// One server with its store, hub and service; `tokens` empty: loopback without tokens.
class Server {
 public:
  explicit Server(const std::string& tokens = "", CaseLimits limits = {}) {
    Authenticator auth = Authenticator::local();
    if (!tokens.empty()) {
      auto parsed = Authenticator::from_text(tokens, "tokens");
      EXPECT_TRUE(parsed.ok());
      auth = std::move(*parsed);
    }
    ServiceOptions options;
    options.limits = limits;
    options.threads = 4;
    options.max_concurrent = 2;
    options.heartbeat_interval = std::chrono::milliseconds(300);
    options.on_submit = [this] { ++submits_; };
    options.throughput = [] { return 1.0e6; };
    service_ = std::make_unique<SimulationService>(*store_, hub_, nullptr, std::move(auth),
                                                   std::move(options));
    grpc::EnableDefaultHealthCheckService(true);
    grpc::ServerBuilder builder;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port_);
    builder.RegisterService(service_.get());
    server_ = builder.BuildAndStart();
    EXPECT_NE(port_, 0);
    server_->GetHealthCheckService()->SetServingStatus("hotbed.v1.SimulationService", true);
    channel_ = grpc::CreateChannel("127.0.0.1:" + std::to_string(port_),
                                   grpc::InsecureChannelCredentials());
    stub_ = v1::SimulationService::NewStub(channel_);
  }
  ~Server() {
    stop();
    service_.reset();
  }

  /// Shuts the server down as hotbed-server does on SIGTERM.
  void stop() {
    if (stopped_) return;
    stopped_ = true;
    service_->begin_shutdown();
    server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(2));
    server_->Wait();
  }

  v1::SimulationService::Stub& stub() { return *stub_; }
  grpc::Channel& channel() { return *channel_; }
  JobStore& store() { return *store_; }
  StreamHub& hub() { return hub_; }
  int submits() const { return submits_; }

 private:
  test_support::TempStore store_{"hotbed-service-test"};
  StreamHub hub_;
  std::unique_ptr<SimulationService> service_;
  std::unique_ptr<grpc::Server> server_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::SimulationService::Stub> stub_;
  int port_ = 0;
  bool stopped_ = false;
  std::atomic<int> submits_{0};
};

std::unique_ptr<grpc::ClientContext> context(const std::string& token = "") {
  auto c = std::make_unique<grpc::ClientContext>();
  if (!token.empty()) c->AddMetadata("authorization", "Bearer " + token);
  c->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(20));
  return c;
}

grpc::Status submit(Server& s, const v1::CaseSpec& spec, v1::Job& job,
                    const std::string& request_id = "", const std::string& token = "",
                    const std::map<std::string, std::string>& labels = {}) {
  v1::SubmitJobRequest r;
  r.set_request_id(request_id);
  *r.mutable_case_spec() = spec;
  for (const auto& [k, v] : labels) (*r.mutable_labels())[k] = v;
  auto c = context(token);
  return s.stub().SubmitJob(c.get(), r, &job);
}

// Simulates a worker: RUNNING, `frames` stats frames, SUCCEEDED; stored, published, closed.
void run_fake_worker(Server& s, const std::string& id, int frames) {
  auto claimed = s.store().next_queued();
  ASSERT_TRUE(claimed.ok());
  const auto publish = [&](const v1::JobEvent& e, const char* kind) {
    auto seq = s.store().append_event(id, kind, e.SerializeAsString());
    ASSERT_TRUE(seq.ok());
    s.hub().publish(id, *seq);
  };
  publish(make_state_change(v1::JOB_STATE_QUEUED, v1::JOB_STATE_RUNNING, ""), "state");
  for (int i = 0; i < frames; ++i) {
    v1::JobEvent e;
    e.mutable_stats_frame()->set_step(100 * (i + 1));
    e.mutable_stats_frame()->set_time_s(0.001 * (i + 1));
    publish(e, "frame");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(s.store().transition(id, JobState::kRunning, JobState::kSucceeded, "").ok());
  publish(make_state_change(v1::JOB_STATE_RUNNING, v1::JOB_STATE_SUCCEEDED, ""), "state");
  s.hub().close(id);
}

struct Watched {
  grpc::Status status;
  std::vector<v1::JobEvent> events;  ///< heartbeats left out
  int heartbeats = 0;
};

Watched watch(Server& s, const std::string& id, std::uint64_t from_seq = 0,
              const std::string& token = "", int stop_after = -1) {
  v1::WatchJobRequest r;
  r.set_job_id(id);
  r.set_from_seq(from_seq);
  auto c = context(token);
  auto reader = s.stub().WatchJob(c.get(), r);
  Watched w;
  v1::JobEvent e;
  while (reader->Read(&e)) {
    if (e.has_heartbeat()) {
      ++w.heartbeats;
      continue;
    }
    w.events.push_back(e);
    if (stop_after > 0 && static_cast<int>(w.events.size()) == stop_after) {
      c->TryCancel();
      break;
    }
  }
  w.status = reader->Finish();
  return w;
}

google::rpc::BadRequest bad_request_of(const grpc::Status& status) {
  google::rpc::Status rich;
  google::rpc::BadRequest bad;
  EXPECT_TRUE(rich.ParseFromString(status.error_details()));
  EXPECT_EQ(rich.code(), static_cast<int>(grpc::StatusCode::INVALID_ARGUMENT));
  EXPECT_GE(rich.details_size(), 1);
  if (rich.details_size() > 0) {
    EXPECT_TRUE(rich.details(0).UnpackTo(&bad));
  }
  return bad;
}

bool names_field(const google::rpc::BadRequest& bad, const std::string& field) {
  for (const auto& v : bad.field_violations()) {
    if (v.field() == field) return true;
  }
  return false;
}

}  // namespace

TEST(ServerService, SubmitQueuesAndGetReturnsTheJob) {
  Server s;
  v1::Job job;
  ASSERT_TRUE(submit(s, small_case(), job).ok());
  EXPECT_TRUE(is_job_id(job.id()));
  EXPECT_EQ(job.state(), v1::JOB_STATE_QUEUED);
  EXPECT_EQ(job.owner(), "local");
  EXPECT_EQ(job.name(), "small");
  EXPECT_EQ(s.submits(), 1);

  v1::GetJobRequest r;
  r.set_job_id(job.id());
  v1::Job got;
  auto c = context();
  ASSERT_TRUE(s.stub().GetJob(c.get(), r, &got).ok());
  EXPECT_EQ(got.state(), v1::JOB_STATE_QUEUED);
  EXPECT_EQ(got.case_spec().particles().species(0).count(), 20);
}

// `hotbed status` shows the defluidization forecast from the newest frame the server holds of a
// RUNNING job (Job.newest_frame); a job that is not running has none.
TEST(ServerService, GetJobOfARunningJobCarriesItsNewestFrame) {
  Server s;
  v1::Job job;
  ASSERT_TRUE(submit(s, small_case(), job).ok());
  ASSERT_TRUE(s.store().next_queued().ok());  // a worker claims it: RUNNING
  for (int i = 1; i <= 3; ++i) {
    v1::JobEvent e;
    e.mutable_stats_frame()->set_time_s(2.0 * i);
    e.mutable_stats_frame()->set_defluidization_index(0.1 * i);
    if (i == 3) {
      e.mutable_stats_frame()->set_defluidization_forecast_s(6.0);
      e.mutable_stats_frame()->set_defluidization_forecast_low_s(1.6);
      e.mutable_stats_frame()->set_defluidization_forecast_high_s(14.7);
    }
    auto seq = s.store().append_event(job.id(), "frame", e.SerializeAsString());
    ASSERT_TRUE(seq.ok());
    s.hub().publish(JobEvent{job.id(), *seq, "frame", e.SerializeAsString(), 0});
  }
  const auto get = [&] {
    v1::GetJobRequest r;
    r.set_job_id(job.id());
    r.set_view(v1::JOB_VIEW_BASIC);
    v1::Job got;
    auto c = context();
    EXPECT_TRUE(s.stub().GetJob(c.get(), r, &got).ok());
    return got;
  };
  const v1::Job running = get();
  ASSERT_TRUE(running.has_newest_frame());
  EXPECT_EQ(running.newest_frame().time_s(), 6.0) << "the newest, not the first";
  EXPECT_EQ(running.newest_frame().defluidization_forecast_s(), 6.0);
  EXPECT_EQ(running.newest_frame().defluidization_forecast_high_s(), 14.7);
  ASSERT_TRUE(s.store().transition(job.id(), JobState::kRunning, JobState::kSucceeded, "").ok());
  EXPECT_FALSE(get().has_newest_frame()) << "a finished job forecasts nothing";
}

// A megabyte of job id is an INVALID_ARGUMENT that quotes only its start, not a status too
// large for gRPC's metadata (which the client would see as INTERNAL).
TEST(ServerService, AHugeJobIdIsRefusedWithAShortMessage) {
  Server s;
  v1::GetJobRequest r;
  r.set_job_id("j-" + std::string(1 << 20, 'a'));
  v1::Job got;
  auto c = context();
  const grpc::Status status = s.stub().GetJob(c.get(), r, &got);
  ASSERT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << status.error_message();
  EXPECT_TRUE(names_field(bad_request_of(status), "job_id"));
  const auto violations = bad_request_of(status).field_violations();
  ASSERT_FALSE(violations.empty());
  EXPECT_LT(violations[0].description().size(), 300u) << violations[0].description();
  EXPECT_NE(violations[0].description().find("(1048578 bytes)"), std::string::npos);
}

TEST(ServerService, SubmitIsIdempotentByRequestId) {
  Server s;
  v1::Job a, b, c;
  ASSERT_TRUE(submit(s, small_case(), a, "req-1").ok());
  ASSERT_TRUE(submit(s, small_case(), b, "req-1").ok());
  EXPECT_EQ(a.id(), b.id());
  const grpc::Status other = submit(s, small_case(30), c, "req-1");
  EXPECT_EQ(other.error_code(), grpc::StatusCode::ALREADY_EXISTS);
  google::rpc::Status rich;
  ASSERT_TRUE(rich.ParseFromString(other.error_details()));
  google::rpc::ResourceInfo info;
  ASSERT_TRUE(rich.details(0).UnpackTo(&info));
  EXPECT_EQ(info.resource_name(), a.id());
  // The job's history has exactly one first StateChange.
  auto events = s.store().events(a.id(), 1, 10);
  ASSERT_TRUE(events.ok());
  EXPECT_EQ(events->size(), 1u);
}

TEST(ServerService, InvalidCaseGivesBadRequestNamingTheField) {
  Server s;
  v1::CaseSpec spec = small_case();
  spec.mutable_contact()->set_restitution(1.7);
  v1::Job job;
  const grpc::Status status = submit(s, spec, job);
  ASSERT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_TRUE(names_field(bad_request_of(status), "case_spec.contact.restitution"))
      << status.error_message();

  v1::SubmitJobRequest empty;
  auto c = context();
  const grpc::Status missing = s.stub().SubmitJob(c.get(), empty, &job);
  ASSERT_EQ(missing.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_TRUE(names_field(bad_request_of(missing), "case_spec"));
}

TEST(ServerService, ServerLimitsAndQueueFull) {
  CaseLimits limits;
  limits.max_particles = 10;
  Server s("", limits);
  v1::Job job;
  const grpc::Status over = submit(s, small_case(20), job);
  ASSERT_EQ(over.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(over.error_message().find("max_particles"), std::string::npos);

  CaseLimits queue;
  queue.max_queued_jobs = 1;
  Server q("", queue);
  ASSERT_TRUE(submit(q, small_case(), job).ok());
  EXPECT_EQ(submit(q, small_case(), job).error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
}

// A server started without limits given still refuses the absurd (defaults, case_check.h):
// each refusal names the limit, and ServerInfo lists them.
TEST(ServerService, DefaultLimitsRefuseAbsurdCasesNamingTheLimit) {
  Server s;
  const auto refused_by = [&](v1::CaseSpec spec, const std::string& limit) {
    v1::Job job;
    const grpc::Status status = submit(s, spec, job);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << limit;
    EXPECT_NE(status.error_message().find(limit), std::string::npos)
        << limit << ": " << status.error_message();
  };
  v1::CaseSpec many = small_case();  // 2 million spheres in a bed of 10 m × 10 m: they fit
  many.mutable_geometry()->set_width_m(10.0);
  many.mutable_geometry()->set_height_m(10.0);
  many.mutable_particles()->mutable_species(0)->set_count(2'000'000);
  refused_by(many, "max_particles");
  v1::CaseSpec long_run = small_case();  // (1e300 s is refused as uncountable steps)
  long_run.mutable_numerics()->set_duration_s(5000.0);
  refused_by(long_run, "max_simulated_time_s");
  v1::CaseSpec tiny_step = small_case();
  tiny_step.mutable_numerics()->set_dem_time_step_s(1e-12);
  tiny_step.mutable_numerics()->set_cfd_time_step_s(1e-12);
  refused_by(tiny_step, "max_dem_steps");

  grpc::ClientContext c;
  v1::ServerInfo info;
  ASSERT_TRUE(s.stub().GetServerInfo(&c, v1::GetServerInfoRequest(), &info).ok());
  EXPECT_EQ(info.limits().max_particles(), 1'000'000);
  EXPECT_EQ(info.limits().max_dem_steps(), 1'000'000'000);
  EXPECT_EQ(info.limits().max_simulated_time_s(), 1000.0);
}

TEST(ServerService, QueuedJobsKnowTheirPlaceInTheSharedQueue) {
  Server s("tok-a alice\ntok-b bob\n");  // no workers: every job stays QUEUED
  v1::Job a, b, c;
  ASSERT_TRUE(submit(s, small_case(), a, "", "tok-a").ok());
  ASSERT_TRUE(submit(s, small_case(), b, "", "tok-b").ok());
  ASSERT_TRUE(submit(s, small_case(), c, "", "tok-a").ok());
  EXPECT_EQ(a.queue_position(), 1);
  EXPECT_EQ(b.queue_position(), 2);  // bob's job is in the same queue
  EXPECT_EQ(c.queue_position(), 3);
  v1::CancelJobRequest cancel;
  cancel.set_job_id(a.id());
  v1::Job cancelled;
  auto ctx = context("tok-a");
  ASSERT_TRUE(s.stub().CancelJob(ctx.get(), cancel, &cancelled).ok());
  EXPECT_EQ(cancelled.queue_position(), 0) << "a cancelled job is out of the queue";
  v1::GetJobRequest get;
  get.set_job_id(c.id());
  v1::Job now;
  auto ctx2 = context("tok-a");
  ASSERT_TRUE(s.stub().GetJob(ctx2.get(), get, &now).ok());
  EXPECT_EQ(now.queue_position(), 2);
}

TEST(ServerService, JobsAreInvisibleToOtherIdentities) {
  Server s("tok-a alice\n# a comment\ntok-b bob\n");
  v1::Job job;
  ASSERT_TRUE(submit(s, small_case(), job, "", "tok-a").ok());
  EXPECT_EQ(job.owner(), "alice");

  v1::GetJobRequest get;
  get.set_job_id(job.id());
  v1::Job got;
  auto c1 = context("tok-b");
  EXPECT_EQ(s.stub().GetJob(c1.get(), get, &got).error_code(), grpc::StatusCode::NOT_FOUND);
  v1::CancelJobRequest cancel;
  cancel.set_job_id(job.id());
  auto c2 = context("tok-b");
  EXPECT_EQ(s.stub().CancelJob(c2.get(), cancel, &got).error_code(), grpc::StatusCode::NOT_FOUND);
  auto c3 = context();
  EXPECT_EQ(s.stub().GetJob(c3.get(), get, &got).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  auto c4 = context("tok-unknown");
  EXPECT_EQ(s.stub().GetJob(c4.get(), get, &got).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  auto c5 = context("tok-a");
  EXPECT_TRUE(s.stub().GetJob(c5.get(), get, &got).ok());

  v1::GetServerInfoRequest info_request;
  v1::ServerInfo info;
  auto c6 = context("tok-b");
  ASSERT_TRUE(s.stub().GetServerInfo(c6.get(), info_request, &info).ok());
  EXPECT_EQ(info.caller_identity(), "bob");
  EXPECT_EQ(info.queue_depth(), 1);
  EXPECT_EQ(info.threads(), 4);
  EXPECT_EQ(info.version(), HOTBED_VERSION);
}

// Three tokens: alice, bob and alice's read-only dashboard. The dashboard sees alice's jobs and
// nothing of bob's, and may not change anything: PERMISSION_DENIED on submit, cancel and delete,
// with the job as it was.
TEST(ServerService, AReadOnlyTokenReadsItsIdentitysJobsAndChangesNothing) {
  Server s("tok-a alice\ntok-b bob\ntok-d alice read-only\n");
  v1::Job alices, bobs, got;
  ASSERT_TRUE(submit(s, small_case(), alices, "", "tok-a").ok());
  ASSERT_TRUE(submit(s, small_case(), bobs, "", "tok-b").ok());

  v1::GetJobRequest get;
  get.set_job_id(alices.id());
  auto c1 = context("tok-d");
  ASSERT_TRUE(s.stub().GetJob(c1.get(), get, &got).ok());
  EXPECT_EQ(got.owner(), "alice");
  get.set_job_id(bobs.id());
  auto c2 = context("tok-d");
  EXPECT_EQ(s.stub().GetJob(c2.get(), get, &got).error_code(), grpc::StatusCode::NOT_FOUND);
  v1::ListJobsRequest list;
  v1::ListJobsResponse listed;
  auto c3 = context("tok-d");
  ASSERT_TRUE(s.stub().ListJobs(c3.get(), list, &listed).ok());
  ASSERT_EQ(listed.jobs_size(), 1);
  EXPECT_EQ(listed.jobs(0).id(), alices.id());

  v1::Job refused;
  const grpc::Status submitted = submit(s, small_case(), refused, "", "tok-d");
  EXPECT_EQ(submitted.error_code(), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_NE(submitted.error_message().find("read-only"), std::string::npos);
  v1::CancelJobRequest cancel;
  cancel.set_job_id(alices.id());
  auto c4 = context("tok-d");
  EXPECT_EQ(s.stub().CancelJob(c4.get(), cancel, &got).error_code(),
            grpc::StatusCode::PERMISSION_DENIED);
  v1::DeleteJobRequest del;
  del.set_job_id(alices.id());
  del.set_force(true);
  v1::DeleteJobResponse deleted;
  auto c5 = context("tok-d");
  EXPECT_EQ(s.stub().DeleteJob(c5.get(), del, &deleted).error_code(),
            grpc::StatusCode::PERMISSION_DENIED);
  get.set_job_id(alices.id());
  auto c6 = context("tok-a");
  ASSERT_TRUE(s.stub().GetJob(c6.get(), get, &got).ok()) << "the job is still there";
  EXPECT_EQ(got.state(), v1::JOB_STATE_QUEUED);
  EXPECT_EQ(s.submits(), 2);
}

TEST(ServerService, CancelAndDelete) {
  Server s;
  v1::Job job;
  ASSERT_TRUE(submit(s, small_case(), job).ok());
  v1::CancelJobRequest cancel;
  cancel.set_job_id(job.id());
  v1::Job cancelled;
  auto c1 = context();
  ASSERT_TRUE(s.stub().CancelJob(c1.get(), cancel, &cancelled).ok());
  EXPECT_EQ(cancelled.state(), v1::JOB_STATE_CANCELLED);
  const Watched w = watch(s, job.id());
  ASSERT_TRUE(w.status.ok()) << w.status.error_message();
  ASSERT_EQ(w.events.size(), 2u);
  EXPECT_EQ(w.events[1].state_change().to_state(), v1::JOB_STATE_CANCELLED);

  v1::DeleteJobRequest del;
  del.set_job_id(job.id());
  v1::DeleteJobResponse deleted;
  auto c2 = context();
  ASSERT_TRUE(s.stub().DeleteJob(c2.get(), del, &deleted).ok());
  v1::GetJobRequest get;
  get.set_job_id(job.id());
  auto c3 = context();
  EXPECT_EQ(s.stub().GetJob(c3.get(), get, &cancelled).error_code(), grpc::StatusCode::NOT_FOUND);

  v1::Job queued;
  ASSERT_TRUE(submit(s, small_case(), queued).ok());
  del.set_job_id(queued.id());
  auto c4 = context();
  EXPECT_EQ(s.stub().DeleteJob(c4.get(), del, &deleted).error_code(),
            grpc::StatusCode::FAILED_PRECONDITION);
  get.set_job_id("not-a-job");
  auto c5 = context();
  EXPECT_EQ(s.stub().GetJob(c5.get(), get, &cancelled).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
}

TEST(ServerService, ListJobsPagesNewestFirstWithFilters) {
  Server s;
  std::vector<std::string> ids;
  for (int i = 0; i < 7; ++i) {
    v1::Job job;
    ASSERT_TRUE(submit(s, small_case(), job, "", "", {{"sweep", i % 2 ? "odd" : "even"}}).ok());
    ids.push_back(job.id());
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::vector<std::string> seen;
  std::string token;
  int pages = 0;
  do {
    v1::ListJobsRequest r;
    r.set_page_size(3);
    r.set_page_token(token);
    v1::ListJobsResponse page;
    auto c = context();
    ASSERT_TRUE(s.stub().ListJobs(c.get(), r, &page).ok());
    for (const auto& j : page.jobs()) {
      seen.push_back(j.id());
      EXPECT_FALSE(j.has_case_spec());
    }
    token = page.next_page_token();
    ++pages;
  } while (!token.empty() && pages < 10);
  EXPECT_EQ(pages, 3);
  std::vector<std::string> newest_first(ids.rbegin(), ids.rend());
  EXPECT_EQ(seen, newest_first);

  v1::ListJobsRequest odd;
  (*odd.mutable_label_selector())["sweep"] = "odd";
  odd.add_states(v1::JOB_STATE_QUEUED);
  v1::ListJobsResponse page;
  auto c = context();
  ASSERT_TRUE(s.stub().ListJobs(c.get(), odd, &page).ok());
  EXPECT_EQ(page.jobs_size(), 3);

  v1::ListJobsRequest bad;
  bad.set_page_token("garbage");
  auto c2 = context();
  EXPECT_EQ(s.stub().ListJobs(c2.get(), bad, &page).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
}

TEST(ServerService, ValidateCaseEstimatesCost) {
  Server s;
  v1::ValidateCaseRequest r;
  *r.mutable_case_spec() = small_case(20);
  v1::ValidateCaseResponse response;
  auto c = context();
  ASSERT_TRUE(s.stub().ValidateCase(c.get(), r, &response).ok());
  EXPECT_EQ(response.violations_size(), 0);
  ASSERT_TRUE(response.has_estimate());
  EXPECT_EQ(response.estimate().particles(), 20);
  EXPECT_EQ(response.estimate().dem_steps(), 40000);  // (0.01 + 0.01) s / 5e-7 s
  EXPECT_EQ(response.estimate().particle_steps(), 800000);
  EXPECT_GE(response.estimate().memory_bytes(), 20 * 400);
  EXPECT_NEAR(response.estimate().wall_seconds_estimate(), 0.8, 1e-9);
  EXPECT_TRUE(response.estimate().throughput_measured());

  r.mutable_case_spec()->mutable_contact()->set_restitution(1.7);
  v1::ValidateCaseResponse invalid;
  auto c2 = context();
  ASSERT_TRUE(s.stub().ValidateCase(c2.get(), r, &invalid).ok());
  ASSERT_GE(invalid.violations_size(), 1);
  EXPECT_EQ(invalid.violations(0).field(), "case_spec.contact.restitution");
  EXPECT_FALSE(invalid.has_estimate());
}

TEST(ServerService, WatchJobStreamsHistoryLiveEventsAndResumes) {
  Server s;
  v1::Job job;
  ASSERT_TRUE(submit(s, small_case(), job).ok());
  auto live = std::async(std::launch::async, [&] { return watch(s, job.id()); });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  run_fake_worker(s, job.id(), 3);
  const Watched w = live.get();
  ASSERT_TRUE(w.status.ok()) << w.status.error_message();
  ASSERT_EQ(w.events.size(), 6u);  // QUEUED, RUNNING, 3 frames, SUCCEEDED
  for (std::size_t i = 0; i < w.events.size(); ++i) EXPECT_EQ(w.events[i].seq(), i + 1);
  EXPECT_EQ(w.events[0].state_change().to_state(), v1::JOB_STATE_QUEUED);
  EXPECT_EQ(w.events[1].state_change().to_state(), v1::JOB_STATE_RUNNING);
  EXPECT_EQ(w.events[3].stats_frame().step(), 200);
  EXPECT_EQ(w.events[5].state_change().to_state(), v1::JOB_STATE_SUCCEEDED);

  // Resume after seq 3: 4, 5, 6 and nothing else.
  const Watched resumed = watch(s, job.id(), 4);
  ASSERT_TRUE(resumed.status.ok());
  ASSERT_EQ(resumed.events.size(), 3u);
  EXPECT_EQ(resumed.events[0].seq(), 4u);
  EXPECT_EQ(resumed.events[2].seq(), 6u);
  // A late watcher of the finished job gets the whole history.
  const Watched late = watch(s, job.id());
  ASSERT_TRUE(late.status.ok());
  EXPECT_EQ(late.events.size(), 6u);
  // Beyond the last seq + 1.
  EXPECT_EQ(watch(s, job.id(), 8).status.error_code(), grpc::StatusCode::OUT_OF_RANGE);
  EXPECT_TRUE(watch(s, job.id(), 7).status.ok());
}

TEST(ServerService, WatchJobSendsHeartbeatsWhileIdleAndResumesWithoutGap) {
  Server s;
  v1::Job job;
  ASSERT_TRUE(submit(s, small_case(), job).ok());
  // Idle: heartbeats repeat the last seq; cut the stream after the first event.
  const Watched first = watch(s, job.id(), 0, "", 1);
  ASSERT_EQ(first.events.size(), 1u);
  auto live = std::async(std::launch::async, [&] { return watch(s, job.id(), 2); });
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  run_fake_worker(s, job.id(), 3);
  const Watched rest = live.get();
  ASSERT_TRUE(rest.status.ok());
  EXPECT_GE(rest.heartbeats, 1);
  ASSERT_EQ(rest.events.size(), 5u);
  EXPECT_EQ(rest.events.front().seq(), 2u);
  EXPECT_EQ(rest.events.back().seq(), 6u);
}

TEST(ServerService, TwentyConcurrentWatchersGetEveryEvent) {
  Server s;
  v1::Job job;
  ASSERT_TRUE(submit(s, small_case(), job).ok());
  std::vector<std::future<Watched>> watchers;
  for (int i = 0; i < 20; ++i) {
    watchers.push_back(std::async(std::launch::async, [&] { return watch(s, job.id()); }));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  run_fake_worker(s, job.id(), 10);
  for (auto& f : watchers) {
    const Watched w = f.get();
    ASSERT_TRUE(w.status.ok()) << w.status.error_message();
    ASSERT_EQ(w.events.size(), 13u);
    for (std::size_t i = 0; i < w.events.size(); ++i) EXPECT_EQ(w.events[i].seq(), i + 1);
  }
}

TEST(ServerService, ForcedDeleteOfARunningJobHappensOnceItStops) {
  Server s;
  v1::Job job;
  ASSERT_TRUE(submit(s, small_case(), job).ok());
  v1::CancelJobRequest cancel;
  cancel.set_job_id(job.id());
  v1::Job cancelled;
  auto live = std::async(std::launch::async, [&] { return watch(s, job.id()); });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  // RUNNING, as a worker would leave it; then a forced delete after the worker stops.
  ASSERT_TRUE(s.store().next_queued().ok());
  v1::DeleteJobRequest del;
  del.set_job_id(job.id());
  del.set_force(true);
  v1::DeleteJobResponse deleted;
  auto c = context();
  ASSERT_TRUE(s.stub().DeleteJob(c.get(), del, &deleted).ok());
  ASSERT_TRUE(s.store().transition(job.id(), JobState::kRunning, JobState::kCancelled, "").ok());
  s.hub().close(job.id());  // the worker's last act
  // The stream ends: NOT_FOUND when the delete came first, else OK after the job's end.
  const Watched w = live.get();
  EXPECT_TRUE(w.status.ok() || w.status.error_code() == grpc::StatusCode::NOT_FOUND)
      << w.status.error_message();
  // The delete waits for the worker to stop, then happens without another call.
  v1::GetJobRequest get;
  get.set_job_id(job.id());
  grpc::Status status;
  for (int i = 0; i < 100; ++i) {
    auto c2 = context();
    status = s.stub().GetJob(c2.get(), get, &cancelled);
    if (status.error_code() == grpc::StatusCode::NOT_FOUND) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND);
}

TEST(ServerService, ShutdownEndsWatchesWithUnavailable) {
  Server s;
  v1::Job job;
  ASSERT_TRUE(submit(s, small_case(), job).ok());
  auto live = std::async(std::launch::async, [&] { return watch(s, job.id()); });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto t0 = std::chrono::steady_clock::now();
  s.stop();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(2));
  const Watched w = live.get();
  EXPECT_EQ(w.status.error_code(), grpc::StatusCode::UNAVAILABLE) << w.status.error_message();
  EXPECT_EQ(w.events.size(), 1u);
}

TEST(ServerService, FetchArtifactStreamsChunksWithChecksumAndResumes) {
  Server s;
  v1::Job job;
  ASSERT_TRUE(submit(s, small_case(), job).ok());
  const auto fetch = [&](const std::string& name, std::int64_t offset, std::string& data,
                         std::string& sha, std::int64_t& total, int& chunks) {
    v1::FetchArtifactRequest r;
    r.set_job_id(job.id());
    r.set_name(name);
    r.set_offset(offset);
    auto c = context();
    auto reader = s.stub().FetchArtifact(c.get(), r);
    v1::ArtifactChunk chunk;
    chunks = 0;
    while (reader->Read(&chunk)) {
      EXPECT_LE(chunk.data().size(), 1u << 20);
      EXPECT_EQ(chunk.offset(), offset + static_cast<std::int64_t>(data.size()));
      data += chunk.data();
      sha = chunk.sha256();
      total = chunk.total_size();
      ++chunks;
    }
    return reader->Finish();
  };
  std::string data, sha;
  std::int64_t total = 0;
  int chunks = 0;
  // Results only once the job is terminal; case.json from submission on.
  EXPECT_EQ(fetch("results.h5", 0, data, sha, total, chunks).error_code(),
            grpc::StatusCode::FAILED_PRECONDITION);
  ASSERT_TRUE(fetch("case.json", 0, data, sha, total, chunks).ok());
  EXPECT_EQ(sha, sha256_hex(data));
  EXPECT_EQ(fetch("secrets.txt", 0, data, sha, total, chunks).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);

  run_fake_worker(s, job.id(), 1);
  std::string bytes(2'500'000, '\0');
  std::mt19937 rng(3);
  for (char& b : bytes) b = static_cast<char>(rng());
  auto dir = s.store().job_dir(job.id());
  ASSERT_TRUE(dir.ok());
  std::ofstream(*dir / "results.h5", std::ios::binary) << bytes;

  data.clear();
  ASSERT_TRUE(fetch("results.h5", 0, data, sha, total, chunks).ok());
  EXPECT_EQ(chunks, 3);
  EXPECT_EQ(total, 2'500'000);
  EXPECT_EQ(data, bytes);
  EXPECT_EQ(sha, sha256_hex(bytes));

  std::string tail;
  ASSERT_TRUE(fetch("results.h5", 1'200'000, tail, sha, total, chunks).ok());
  EXPECT_EQ(tail, bytes.substr(1'200'000));
  EXPECT_EQ(sha, sha256_hex(bytes));
  std::string none;
  ASSERT_TRUE(fetch("results.h5", 2'500'000, none, sha, total, chunks).ok());
  EXPECT_EQ(chunks, 1);
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(fetch("results.h5", 2'500'001, none, sha, total, chunks).error_code(),
            grpc::StatusCode::OUT_OF_RANGE);
  EXPECT_EQ(fetch("checkpoint.h5", 0, none, sha, total, chunks).error_code(),
            grpc::StatusCode::NOT_FOUND);
}

TEST(ServerService, HealthCheckServes) {
  Server s;
  grpc::GenericStub generic(
      std::shared_ptr<grpc::ChannelInterface>(&s.channel(), [](grpc::ChannelInterface*) {}));
  for (const std::string service : {"", "hotbed.v1.SimulationService"}) {
    // grpc.health.v1.HealthCheckRequest{service}: field 1, length-delimited.
    std::string request;
    if (!service.empty()) request = std::string("\x0a", 1) + char(service.size()) + service;
    grpc::Slice slice(request);
    grpc::ByteBuffer in(&slice, 1), out;
    grpc::ClientContext c;
    std::promise<grpc::Status> done;
    generic.UnaryCall(&c, "/grpc.health.v1.Health/Check", grpc::StubOptions(), &in, &out,
                      [&](grpc::Status st) { done.set_value(st); });
    ASSERT_TRUE(done.get_future().get().ok());
    std::vector<grpc::Slice> slices;
    ASSERT_TRUE(out.Dump(&slices).ok());
    std::string response;
    for (const auto& sl : slices)
      response.append(reinterpret_cast<const char*>(sl.begin()), sl.size());
    EXPECT_EQ(response, std::string("\x08\x01", 2)) << service;  // status: SERVING
  }
}

TEST(ServerService, LoopbackAddresses) {
  EXPECT_TRUE(is_loopback_address("127.0.0.1:50051"));
  EXPECT_TRUE(is_loopback_address("localhost:1"));
  EXPECT_TRUE(is_loopback_address("[::1]:50051"));
  EXPECT_FALSE(is_loopback_address("0.0.0.0:50051"));
  EXPECT_FALSE(is_loopback_address("[::]:50051"));
  EXPECT_FALSE(is_loopback_address("10.1.2.3:50051"));
  EXPECT_FALSE(is_loopback_address("127.example.com:1"));
}

TEST(ServerService, TokensFileFormat) {
  auto ok = Authenticator::from_text("# tokens\n\ntok-a alice  # the first\n tok-b\tbob\n", "f");
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok->token_count(), 2u);
  EXPECT_EQ(ok->identify("Bearer tok-a"), std::optional<std::string>("alice"));
  EXPECT_EQ(ok->identify("Bearer tok-b"), std::optional<std::string>("bob"));
  EXPECT_FALSE(ok->identify("Bearer tok-c"));
  EXPECT_FALSE(ok->identify("tok-a"));
  EXPECT_FALSE(ok->identify(std::nullopt));
  EXPECT_EQ(Authenticator::local().identify(std::nullopt), std::optional<std::string>("local"));
  EXPECT_TRUE(Authenticator::local().may_write(std::nullopt));
  auto roles = Authenticator::from_text("tok-a alice\ntok-r alice read-only\n", "f");
  ASSERT_TRUE(roles.ok());
  EXPECT_EQ(roles->identify("Bearer tok-r"), std::optional<std::string>("alice"));
  EXPECT_TRUE(roles->may_write("Bearer tok-a"));
  EXPECT_FALSE(roles->may_write("Bearer tok-r"));
  EXPECT_FALSE(roles->may_write("Bearer tok-unknown"));

  auto bad = Authenticator::from_text("lonely\ntok a admin\ntok-x x\ntok-x y\n", "f");
  ASSERT_FALSE(bad.ok());
  ASSERT_EQ(bad.error().fields.size(), 3u);
  EXPECT_EQ(bad.error().fields[0].field, "f:1");
  EXPECT_NE(bad.error().fields[1].message.find("role \"admin\""), std::string::npos);
  EXPECT_EQ(bad.error().fields[2].field, "f:4");
  EXPECT_FALSE(Authenticator::from_text("# nothing\n", "f").ok());
}
