#include "server/service/rich_status.h"

#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"
#include "hotbed/core/utf8.h"
#include "server/store/job_store.h"

namespace hotbed::server {
namespace {

const std::string kJobType = "hotbed.v1.Job";

grpc::Status with_detail(grpc::StatusCode code, const std::string& message,
                         const google::protobuf::Message& detail) {
  google::rpc::Status status;
  status.set_code(static_cast<int>(code));
  status.set_message(message);
  status.add_details()->PackFrom(detail);
  return grpc::Status(code, message, status.SerializeAsString());
}

// A client's text in quotes, cut after 64 bytes: an error must fit in gRPC's metadata (8 KiB)
// however long the id a client sent.
// Cut before any byte that is not UTF-8, which a proto string may not carry.
std::string quoted(const std::string& s) {
  constexpr std::size_t kShown = 64;
  std::string shown = s.substr(0, kShown);
  if (const auto bad = first_invalid_utf8(shown)) shown.resize(*bad);
  if (shown.size() == s.size()) return "\"" + s + "\"";
  // A sequence cut at the end is not an error of the client's; only say the bytes it sent.
  return "\"" + shown + "…\" (" + std::to_string(s.size()) + " bytes)";
}

}  // namespace

grpc::Status invalid_argument(const std::string& message, const std::vector<FieldError>& fields) {
  google::rpc::BadRequest bad;
  for (const auto& f : fields) {
    auto* v = bad.add_field_violations();
    v->set_field(f.field);
    v->set_description(f.message);
  }
  std::string text = message;
  for (const auto& f : fields) text += "; " + f.field + ": " + f.message;
  return with_detail(grpc::StatusCode::INVALID_ARGUMENT, text, bad);
}

grpc::Status job_not_found(const std::string& job_id, const std::string& message) {
  google::rpc::ResourceInfo info;
  info.set_resource_type(kJobType);
  info.set_resource_name(job_id);
  info.set_description(message);
  return with_detail(grpc::StatusCode::NOT_FOUND, message, info);
}

grpc::Status job_state_precondition(const std::string& job_id, const std::string& message) {
  google::rpc::PreconditionFailure failure;
  auto* v = failure.add_violations();
  v->set_type("JOB_STATE");
  v->set_subject(job_id);
  v->set_description(message);
  return with_detail(grpc::StatusCode::FAILED_PRECONDITION, message, failure);
}

grpc::Status already_exists(const std::string& job_id, const std::string& message) {
  google::rpc::ResourceInfo info;
  info.set_resource_type(kJobType);
  info.set_resource_name(job_id);
  info.set_description(message);
  return with_detail(grpc::StatusCode::ALREADY_EXISTS, message, info);
}

grpc::Status resource_exhausted(const std::string& subject, const std::string& message) {
  google::rpc::QuotaFailure quota;
  auto* v = quota.add_violations();
  v->set_subject(subject);
  v->set_description(message);
  return with_detail(grpc::StatusCode::RESOURCE_EXHAUSTED, message, quota);
}

grpc::Status from_store_error(const StoreError& error, const std::string& job_id) {
  switch (error.code) {
    case ErrorCode::kInvalidArgument:
      return invalid_argument(error.message, error.fields);
    case ErrorCode::kNotFound:
      return job_not_found(job_id, error.message);
    case ErrorCode::kAlreadyExists:
      return already_exists(job_id, error.message);
    case ErrorCode::kFailedPrecondition:
      return job_state_precondition(job_id, error.message);
    case ErrorCode::kResourceExhausted:
      return resource_exhausted("disk", error.message);
    case ErrorCode::kInternal:
      break;
  }
  return grpc::Status(grpc::StatusCode::INTERNAL, "job store: " + error.to_string());
}

grpc::Status check_job_id(const std::string& job_id, const std::string& field) {
  if (job_id.empty()) return invalid_argument("invalid request", {{field, "must not be empty"}});
  if (!is_job_id(job_id)) {
    return invalid_argument(
        "invalid request",
        {{field, "must be \"j-\" and 16 lower-case hex digits, got " + quoted(job_id)}});
  }
  return grpc::Status::OK;
}

}  // namespace hotbed::server
