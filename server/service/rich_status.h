#pragma once
// gRPC statuses with google.rpc error details (service.proto's file comment): a google.rpc.Status
// with the same code and message and one detail message, serialized into grpc::Status's
// binary error details, which gRPC sends as the `grpc-status-details-bin` trailer.

#include <grpcpp/support/status.h>

#include <string>
#include <vector>

#include "hotbed/core/error.h"
#include "server/store/store_error.h"

namespace hotbed::server {

/// INVALID_ARGUMENT with a google.rpc.BadRequest holding one FieldViolation per error.
grpc::Status invalid_argument(const std::string& message, const std::vector<FieldError>& fields);

/// NOT_FOUND with a google.rpc.ResourceInfo naming the job.
grpc::Status job_not_found(const std::string& job_id, const std::string& message);

/// FAILED_PRECONDITION with a google.rpc.PreconditionFailure of type "JOB_STATE" on the job.
grpc::Status job_state_precondition(const std::string& job_id, const std::string& message);

/// ALREADY_EXISTS with a google.rpc.ResourceInfo naming the existing job (when known).
grpc::Status already_exists(const std::string& job_id, const std::string& message);

/// RESOURCE_EXHAUSTED with a google.rpc.QuotaFailure on `subject`.
grpc::Status resource_exhausted(const std::string& subject, const std::string& message);

/// The status for a store failure, code for code (StoreError → gRPC); `job_id` names the job
/// in the details where there is one.
grpc::Status from_store_error(const StoreError& error, const std::string& job_id = "");

/// INVALID_ARGUMENT for a field path that must hold a job id, or OK when `job_id` is one.
grpc::Status check_job_id(const std::string& job_id, const std::string& field = "job_id");

}  // namespace hotbed::server
