#pragma once
// The CLI's link to hotbed-server: address and token from flags or the environment
// (HOTBED_SERVER, HOTBED_TOKEN), a channel, the bearer token on every call, and errors made
// readable (google.rpc.BadRequest field violations are listed one per line).

#include <grpcpp/grpcpp.h>

#include <memory>
#include <string>

#include "hotbed/v1/service.grpc.pb.h"

namespace hotbed::cli {

struct ServerOptions {
  std::string address;  ///< HOST:PORT; empty: $HOTBED_SERVER, else 127.0.0.1:50051
  std::string token;    ///< bearer token; empty: $HOTBED_TOKEN, else none
  bool json = false;    ///< one JSON object per line for scripts
};

/// Fills empty fields of `options` from the environment and the defaults.
void resolve(ServerOptions& options);

/// A stub over an insecure channel to options.address.
std::unique_ptr<v1::SimulationService::Stub> connect(const ServerOptions& options);

/// Adds the bearer token (if any) to a call.
void authorize(grpc::ClientContext& context, const ServerOptions& options);

/// One unary call with a fresh context carrying the options' token:
/// (stub.*method)(&context, request, &response).
template <typename Request, typename Response>
grpc::Status call(v1::SimulationService::Stub& stub, const ServerOptions& options,
                  grpc::Status (v1::SimulationService::Stub::*method)(grpc::ClientContext*,
                                                                      const Request&, Response*),
                  const Request& request, Response& response) {
  grpc::ClientContext context;
  authorize(context, options);
  return (stub.*method)(&context, request, &response);
}

/// "INVALID_ARGUMENT: message" plus one line per field violation in the status details.
std::string describe(const grpc::Status& status);

/// Prints a failed call to stderr (or as a JSON error line) and returns exit code 1.
int report_failure(const grpc::Status& status, const ServerOptions& options);

}  // namespace hotbed::cli
