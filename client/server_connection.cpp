#include "server_connection.h"

#include <cstdio>
#include <cstdlib>

#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"
#include "hotbed/core/json_quote.h"

namespace hotbed::cli {

namespace {

// Every code by its gRPC name, so that a user can tell a server bug (INTERNAL) from a server
// too old for the call (UNIMPLEMENTED).
const char* code_name(grpc::StatusCode code) {
  switch (code) {
    case grpc::StatusCode::OK:
      return "OK";
    case grpc::StatusCode::CANCELLED:
      return "CANCELLED";
    case grpc::StatusCode::INVALID_ARGUMENT:
      return "INVALID_ARGUMENT";
    case grpc::StatusCode::DEADLINE_EXCEEDED:
      return "DEADLINE_EXCEEDED";
    case grpc::StatusCode::NOT_FOUND:
      return "NOT_FOUND";
    case grpc::StatusCode::ALREADY_EXISTS:
      return "ALREADY_EXISTS";
    case grpc::StatusCode::PERMISSION_DENIED:
      return "PERMISSION_DENIED";
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
      return "RESOURCE_EXHAUSTED";
    case grpc::StatusCode::FAILED_PRECONDITION:
      return "FAILED_PRECONDITION";
    case grpc::StatusCode::OUT_OF_RANGE:
      return "OUT_OF_RANGE";
    case grpc::StatusCode::UNAVAILABLE:
      return "UNAVAILABLE";
    case grpc::StatusCode::UNAUTHENTICATED:
      return "UNAUTHENTICATED";
    case grpc::StatusCode::UNKNOWN:
      return "UNKNOWN";
    case grpc::StatusCode::ABORTED:
      return "ABORTED";
    case grpc::StatusCode::UNIMPLEMENTED:
      return "UNIMPLEMENTED";
    case grpc::StatusCode::INTERNAL:
      return "INTERNAL";
    case grpc::StatusCode::DATA_LOSS:
      return "DATA_LOSS";
    default:  // a number gRPC does not define
      return "UNKNOWN";
  }
}

// Field violations carried in the binary status details, as (field, description) pairs.
std::vector<std::pair<std::string, std::string>> violations(const grpc::Status& status) {
  std::vector<std::pair<std::string, std::string>> out;
  google::rpc::Status details;
  if (status.error_details().empty() || !details.ParseFromString(status.error_details()))
    return out;
  for (const auto& any : details.details()) {
    google::rpc::BadRequest bad;
    if (!any.UnpackTo(&bad)) continue;
    for (const auto& v : bad.field_violations()) out.emplace_back(v.field(), v.description());
  }
  return out;
}

}  // namespace

void resolve(ServerOptions& options) {
  if (options.address.empty()) {
    const char* env = std::getenv("HOTBED_SERVER");
    options.address = env && *env ? env : "127.0.0.1:50051";
  }
  if (options.token.empty()) {
    const char* env = std::getenv("HOTBED_TOKEN");
    if (env) options.token = env;
  }
}

std::unique_ptr<v1::SimulationService::Stub> connect(const ServerOptions& options) {
  return v1::SimulationService::NewStub(
      grpc::CreateChannel(options.address, grpc::InsecureChannelCredentials()));
}

void authorize(grpc::ClientContext& context, const ServerOptions& options) {
  if (!options.token.empty()) context.AddMetadata("authorization", "Bearer " + options.token);
}

std::string describe(const grpc::Status& status) {
  std::string text = std::string(code_name(status.error_code())) + ": " + status.error_message();
  for (const auto& [field, description] : violations(status))
    text += "\n  " + field + ": " + description;
  return text;
}

int report_failure(const grpc::Status& status, const ServerOptions& options) {
  if (!options.json) {
    std::fprintf(stderr, "error: %s\n", describe(status).c_str());
    return 1;
  }
  std::string fields;
  for (const auto& [field, description] : violations(status)) {
    if (!fields.empty()) fields += ",";
    fields += "{\"field\":" + hotbed::json_quote(field) +
              ",\"message\":" + hotbed::json_quote(description) + "}";
  }
  std::printf("{\"event\":\"error\",\"code\":\"%s\",\"message\":%s,\"fields\":[%s]}\n",
              code_name(status.error_code()), hotbed::json_quote(status.error_message()).c_str(),
              fields.c_str());
  return 1;
}

}  // namespace hotbed::cli
