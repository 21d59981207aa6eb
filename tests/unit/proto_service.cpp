// The service protos (DESIGN.md §5): the rpcs and their streaming, the job states, the stats
// frame against the results contract, rich errors through google.protobuf.Any, and a Job that
// carries its case through the wire and JSON.

#include <google/protobuf/any.pb.h>
#include <google/protobuf/descriptor.h>
#include <google/protobuf/util/json_util.h>
#include <google/protobuf/util/message_differencer.h>
#include <grpcpp/create_channel.h>
#include <grpcpp/security/credentials.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"
#include "hotbed/v1/case.pb.h"
#include "hotbed/v1/service.grpc.pb.h"
#include "hotbed/v1/service.pb.h"

namespace hotbed::v1 {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::FieldDescriptor;
using google::protobuf::MethodDescriptor;
using google::protobuf::ServiceDescriptor;

const ServiceDescriptor& service() {
  const ServiceDescriptor* s = Job::descriptor()->file()->FindServiceByName("SimulationService");
  EXPECT_NE(s, nullptr);
  return *s;
}

struct RpcShape {
  std::string name;
  const Descriptor* input;
  const Descriptor* output;
  bool server_streaming;
};

TEST(ProtoService, HasTheNineRpcsWithTheirTypesAndStreaming) {
  const std::vector<RpcShape> expected = {
      {"SubmitJob", SubmitJobRequest::descriptor(), Job::descriptor(), false},
      {"GetJob", GetJobRequest::descriptor(), Job::descriptor(), false},
      {"ListJobs", ListJobsRequest::descriptor(), ListJobsResponse::descriptor(), false},
      {"CancelJob", CancelJobRequest::descriptor(), Job::descriptor(), false},
      {"DeleteJob", DeleteJobRequest::descriptor(), DeleteJobResponse::descriptor(), false},
      {"ValidateCase", ValidateCaseRequest::descriptor(), ValidateCaseResponse::descriptor(),
       false},
      {"WatchJob", WatchJobRequest::descriptor(), JobEvent::descriptor(), true},
      {"FetchArtifact", FetchArtifactRequest::descriptor(), ArtifactChunk::descriptor(), true},
      {"GetServerInfo", GetServerInfoRequest::descriptor(), ServerInfo::descriptor(), false},
  };
  const ServiceDescriptor& s = service();
  EXPECT_EQ(s.full_name(), "hotbed.v1.SimulationService");
  EXPECT_EQ(std::string(SimulationService::service_full_name()), s.full_name());
  ASSERT_EQ(s.method_count(), static_cast<int>(expected.size()));
  for (const RpcShape& rpc : expected) {
    const MethodDescriptor* m = s.FindMethodByName(rpc.name);
    ASSERT_NE(m, nullptr) << rpc.name;
    EXPECT_EQ(m->input_type(), rpc.input) << rpc.name;
    EXPECT_EQ(m->output_type(), rpc.output) << rpc.name;
    EXPECT_FALSE(m->client_streaming()) << rpc.name;
    EXPECT_EQ(m->server_streaming(), rpc.server_streaming) << rpc.name;
  }
}

TEST(ProtoService, StubsAndCallbackServiceAreGenerated) {
  static_assert(std::is_polymorphic_v<SimulationService::CallbackService>);
  static_assert(std::is_base_of_v<SimulationService::StubInterface, SimulationService::Stub>);
  // A channel connects lazily, so a stub builds without a server.
  auto channel = grpc::CreateChannel("127.0.0.1:1", grpc::InsecureChannelCredentials());
  const auto stub = SimulationService::NewStub(channel);
  EXPECT_NE(stub, nullptr);
}

TEST(ProtoService, JobStatesAreTheLifecycle) {
  const auto* states = JobState_descriptor();
  ASSERT_EQ(states->value_count(), 6);
  const std::vector<std::pair<std::string, int>> expected = {
      {"JOB_STATE_UNSPECIFIED", 0}, {"JOB_STATE_QUEUED", 1}, {"JOB_STATE_RUNNING", 2},
      {"JOB_STATE_SUCCEEDED", 3},   {"JOB_STATE_FAILED", 4}, {"JOB_STATE_CANCELLED", 5},
  };
  for (const auto& [name, number] : expected) {
    const auto* value = states->FindValueByName(name);
    ASSERT_NE(value, nullptr) << name;
    EXPECT_EQ(value->number(), number) << name;
  }
  EXPECT_EQ(JobState_Name(JOB_STATE_CANCELLED), "JOB_STATE_CANCELLED");
  JobState parsed = JOB_STATE_UNSPECIFIED;
  ASSERT_TRUE(JobState_Parse("JOB_STATE_SUCCEEDED", &parsed));
  EXPECT_EQ(parsed, JOB_STATE_SUCCEEDED);
}

TEST(ProtoService, StatsFrameHoldsEveryTimeseriesColumn) {
  // DESIGN.md §4 /timeseries, with the unit in the name where there is one, and the extras.
  const std::vector<std::string> columns = {
      "time_s",
      "agglomerate_count",
      "particles_in_agglomerates",
      "largest_agglomerate",
      "mean_particle_temperature_k",
      "max_particle_temperature_k",
      "gas_outlet_temperature_k",
      "pressure_drop_pa",
      "pressure_drop_ratio",
      "bed_height_m",
      "bubble_fraction",
      "contacts",
      "bridges",
      "defluidization_index",
      "step",
      "phase",
      "wall_contacts",
      "kinetic_energy_j",
      "agglomerate_size",
  };
  const Descriptor* frame = StatsFrame::descriptor();
  for (const std::string& column : columns)
    EXPECT_NE(frame->FindFieldByName(column), nullptr) << column;
  // Gas-side columns can be absent (gas off) and say so rather than read as zero.
  EXPECT_TRUE(frame->FindFieldByName("pressure_drop_pa")->has_presence());
  EXPECT_FALSE(frame->FindFieldByName("time_s")->has_presence());
  const Descriptor* histogram = frame->FindFieldByName("agglomerate_size")->message_type();
  ASSERT_NE(histogram, nullptr);
  EXPECT_TRUE(histogram->FindFieldByName("bin_edges")->is_repeated());
  EXPECT_TRUE(histogram->FindFieldByName("counts")->is_repeated());
}

TEST(ProtoService, JobEventIsOneOfItsKinds) {
  const Descriptor* event = JobEvent::descriptor();
  const auto* kinds = event->FindOneofByName("event");
  ASSERT_NE(kinds, nullptr);
  std::vector<std::string> names;
  for (int i = 0; i < kinds->field_count(); ++i) names.push_back(kinds->field(i)->name());
  EXPECT_EQ(names, (std::vector<std::string>{"stats_frame", "state_change", "log_line",
                                             "defluidization_alarm", "heartbeat"}));

  JobEvent e;
  e.set_seq(7);
  e.mutable_state_change()->set_from_state(JOB_STATE_RUNNING);
  e.mutable_state_change()->set_to_state(JOB_STATE_SUCCEEDED);
  e.mutable_heartbeat();  // setting another kind replaces the first
  EXPECT_EQ(e.event_case(), JobEvent::kHeartbeat);
  EXPECT_FALSE(e.has_state_change());
}

TEST(ProtoService, BadRequestRoundTripsThroughAny) {
  google::rpc::BadRequest bad;
  auto* v = bad.add_field_violations();
  v->set_field("case_spec.contact.restitution");
  v->set_description("must be in (0, 1], got 1.7");
  auto* w = bad.add_field_violations();
  w->set_field("case_spec.particles.species[1].count");
  w->set_description("must be >= 0, got -3");

  google::rpc::Status status;
  status.set_code(3);  // INVALID_ARGUMENT
  status.set_message("case has 2 invalid fields");
  ASSERT_TRUE(status.add_details()->PackFrom(bad));
  EXPECT_EQ(status.details(0).type_url(), "type.googleapis.com/google.rpc.BadRequest");

  const std::string wire = status.SerializeAsString();
  google::rpc::Status back;
  ASSERT_TRUE(back.ParseFromString(wire));
  EXPECT_EQ(back.code(), 3);
  ASSERT_EQ(back.details_size(), 1);
  EXPECT_TRUE(back.details(0).Is<google::rpc::BadRequest>());
  EXPECT_FALSE(back.details(0).Is<google::rpc::ErrorInfo>());
  google::rpc::BadRequest unpacked;
  ASSERT_TRUE(back.details(0).UnpackTo(&unpacked));
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(unpacked, bad));
  ASSERT_EQ(unpacked.field_violations_size(), 2);
  EXPECT_EQ(unpacked.field_violations(1).field(), "case_spec.particles.species[1].count");
}

TEST(ProtoService, ErrorDetailsHaveThePublicFieldNumbers) {
  // Wire compatibility with every other google.rpc client depends on these numbers.
  const auto number = [](const Descriptor* d, const char* field) {
    const FieldDescriptor* f = d->FindFieldByName(field);
    return f == nullptr ? -1 : f->number();
  };
  EXPECT_EQ(number(google::rpc::Status::descriptor(), "code"), 1);
  EXPECT_EQ(number(google::rpc::Status::descriptor(), "message"), 2);
  EXPECT_EQ(number(google::rpc::Status::descriptor(), "details"), 3);
  const Descriptor* violation = google::rpc::BadRequest::FieldViolation::descriptor();
  EXPECT_EQ(number(violation, "field"), 1);
  EXPECT_EQ(number(violation, "description"), 2);
  EXPECT_EQ(number(google::rpc::ErrorInfo::descriptor(), "reason"), 1);
  EXPECT_EQ(number(google::rpc::ErrorInfo::descriptor(), "domain"), 2);
  EXPECT_EQ(number(google::rpc::ErrorInfo::descriptor(), "metadata"), 3);
  EXPECT_EQ(number(google::rpc::PreconditionFailure::Violation::descriptor(), "description"), 3);
  EXPECT_EQ(number(google::rpc::ResourceInfo::descriptor(), "description"), 4);
  EXPECT_EQ(number(google::rpc::RetryInfo::descriptor(), "retry_delay"), 1);
  for (const char* name : {"QuotaFailure", "DebugInfo", "Help", "LocalizedMessage", "RequestInfo"})
    EXPECT_NE(google::rpc::ErrorInfo::descriptor()->file()->FindMessageTypeByName(name), nullptr)
        << name;
}

Job sample_job() {
  Job job;
  job.set_id("j-00c0ffee12345678");
  job.set_name("paper 110 C");
  (*job.mutable_labels())["sweep"] = "inlet-t";
  (*job.mutable_labels())["inlet_temperature_k"] = "383.15";
  job.set_state(JOB_STATE_RUNNING);
  job.set_owner("alice");
  job.set_request_id("3f2c9a6e-1b7d-4c55-9d0e-8a1f2b3c4d5e");
  job.mutable_create_time()->set_seconds(1'700'000'000);
  job.mutable_start_time()->set_seconds(1'700'000'030);
  JobProgress* progress = job.mutable_progress();
  progress->set_step(400'000);
  progress->set_total_steps(4'000'000);
  progress->set_simulated_time_s(0.2);
  progress->set_end_time_s(2.0);
  progress->set_particle_steps_per_s(3.5e7);

  CaseSpec* spec = job.mutable_case_spec();
  spec->set_name("paper");
  spec->set_seed(42);
  spec->add_materials()->set_density_kg_per_m3(920.0);
  Species* species = spec->mutable_particles()->add_species();
  species->set_count(2000);
  species->set_diameter_m(1e-3);
  spec->mutable_gas()->set_inlet_temperature_k(383.15);
  spec->mutable_gas()->set_drag(DRAG_MODEL_HUILIN_GIDASPOW);
  spec->mutable_numerics()->set_duration_s(1.0);
  ExplicitParticle* p = spec->mutable_particles()->add_explicit_particles();
  p->mutable_position_m()->set_z(0.01);
  p->set_temperature_k(368.15);
  return job;
}

TEST(ProtoService, JobWithCaseSpecRoundTripsOnTheWire) {
  const Job job = sample_job();
  const std::string wire = job.SerializeAsString();
  Job back;
  ASSERT_TRUE(back.ParseFromString(wire));
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(back, job));
  EXPECT_EQ(back.case_spec().particles().species(0).count(), 2000);
  EXPECT_DOUBLE_EQ(back.case_spec().gas().inlet_temperature_k(), 383.15);
  EXPECT_TRUE(back.case_spec().numerics().has_duration_s());
  EXPECT_FALSE(back.case_spec().numerics().has_dem_time_step_s());
  EXPECT_FALSE(back.has_end_time());
}

TEST(ProtoService, JobWithCaseSpecRoundTripsThroughJson) {
  const Job job = sample_job();
  std::string json;
  ASSERT_TRUE(google::protobuf::util::MessageToJsonString(job, &json).ok());
  EXPECT_NE(json.find("\"JOB_STATE_RUNNING\""), std::string::npos) << json;
  Job back;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(json, &back).ok()) << json;
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(back, job)) << json;
}

TEST(ProtoService, StatsFrameWithAnOpenTopBinRoundTrips) {
  JobEvent e;
  e.set_seq(12);
  StatsFrame* f = e.mutable_stats_frame();
  f->set_time_s(1.25);
  f->set_phase(RUN_PHASE_MAIN);
  f->set_pressure_drop_pa(812.5);
  for (double edge : {1.0, 2.0, 3.0, std::numeric_limits<double>::infinity()})
    f->mutable_agglomerate_size()->add_bin_edges(edge);
  for (std::int64_t count : {1980, 8, 1}) f->mutable_agglomerate_size()->add_counts(count);

  JobEvent back;
  ASSERT_TRUE(back.ParseFromString(e.SerializeAsString()));
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(back, e));
  EXPECT_TRUE(back.stats_frame().has_pressure_drop_pa());
  EXPECT_FALSE(back.stats_frame().has_bubble_fraction());
  EXPECT_EQ(back.stats_frame().agglomerate_size().bin_edges(3),
            std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace hotbed::v1
