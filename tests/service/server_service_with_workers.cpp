// The service with the real worker pool in-process: a small case submitted over gRPC runs to
// SUCCEEDED, WatchJob shows its whole history in order and FetchArtifact returns results.h5
// with the SHA-256 of the file on disk.
#include <google/protobuf/util/json_util.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "hotbed/core/sha256.h"
#include "hotbed/v1/service.grpc.pb.h"
#include "server/service/simulation_service.h"
#include "server/store/job_store.h"
#include "server/worker/worker_pool.h"
#include "temp_store.h"

using namespace hotbed;
using namespace hotbed::server;

TEST(ServerServiceWithWorkers, ASmallCaseRunsToTheEnd) {
  const test_support::TempStore temp("hotbed-e2e");
  JobStore& store = temp.store();
  StreamHub hub;
  CancelRegistry cancels;
  WorkerOptions worker_options;
  worker_options.total_threads = 2;
  WorkerPool pool(store, hub, cancels, worker_options);
  pool.start();
  ServiceOptions options;
  options.on_submit = [&pool] { pool.notify(); };
  options.throughput = [&pool] { return pool.particle_steps_per_second(); };
  auto service =
      std::make_unique<SimulationService>(store, hub, &cancels, Authenticator::local(), options);
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
  builder.RegisterService(service.get());
  auto server = builder.BuildAndStart();
  ASSERT_NE(port, 0);
  auto stub = v1::SimulationService::NewStub(
      grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials()));

  v1::SubmitJobRequest request;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(
                  R"({"name": "e2e",
      "particles": {"species": [{"count": 30, "diameter_m": 1.0e-3}]},
      "geometry": {"width_m": 0.02, "thickness_m": 0.001, "height_m": 0.04},
      "gas": {"enabled": false}, "energy": {"enabled": false}, "bridges": {"enabled": false},
      "numerics": {"dem_time_step_s": 5e-7, "duration_s": 0.005},
      "settling": {"enabled": true, "duration_s": 0.005},
      "output": {"stats_interval_s": 0.001, "snapshot_interval_s": 0.005,
                 "checkpoint_interval_s": 0.005}})",
                  request.mutable_case_spec())
                  .ok());
  v1::Job job;
  {
    grpc::ClientContext c;
    ASSERT_TRUE(stub->SubmitJob(&c, request, &job).ok());
  }
  std::vector<v1::JobEvent> events;
  {
    grpc::ClientContext c;
    c.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(120));
    v1::WatchJobRequest watch;
    watch.set_job_id(job.id());
    auto reader = stub->WatchJob(&c, watch);
    v1::JobEvent e;
    while (reader->Read(&e)) {
      if (!e.has_heartbeat()) events.push_back(e);
    }
    const grpc::Status status = reader->Finish();
    ASSERT_TRUE(status.ok()) << status.error_message();
  }
  ASSERT_GE(events.size(), 4u);
  for (std::size_t i = 0; i < events.size(); ++i) EXPECT_EQ(events[i].seq(), i + 1);
  EXPECT_EQ(events.front().state_change().to_state(), v1::JOB_STATE_QUEUED);
  EXPECT_EQ(events.back().state_change().to_state(), v1::JOB_STATE_SUCCEEDED)
      << events.back().DebugString();
  int frames = 0;
  for (const auto& e : events) frames += e.has_stats_frame() ? 1 : 0;
  EXPECT_GE(frames, 5);

  std::string data, sha;
  {
    grpc::ClientContext c;
    v1::FetchArtifactRequest fetch;
    fetch.set_job_id(job.id());
    fetch.set_name("results.h5");
    auto reader = stub->FetchArtifact(&c, fetch);
    v1::ArtifactChunk chunk;
    while (reader->Read(&chunk)) {
      data += chunk.data();
      sha = chunk.sha256();
    }
    ASSERT_TRUE(reader->Finish().ok());
  }
  std::ifstream in(store.data_dir() / "jobs" / job.id() / "results.h5", std::ios::binary);
  std::ostringstream on_disk;
  on_disk << in.rdbuf();
  EXPECT_EQ(data, on_disk.str());
  EXPECT_EQ(sha, sha256_hex(on_disk.str()));
  EXPECT_GT(pool.particle_steps_per_second(), 0.0);

  service->begin_shutdown();
  server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(2));
  server->Wait();
  pool.stop(true);
  service.reset();
}
