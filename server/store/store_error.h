#pragma once
// Errors of the server's parts as values, each with a code the service maps one to one onto a
// gRPC status (STYLE.md §5); held in hotbed::Result and hotbed::BasicStatus like the engine's
// errors. Nothing here throws across the API.

#include <string>
#include <string_view>
#include <vector>

#include "hotbed/core/error.h"

namespace hotbed::server {

/// The kind of failure, named after the gRPC status the service answers with.
enum class ErrorCode {
  kInvalidArgument,     ///< a bad input; `fields` names each one and its value
  kNotFound,            ///< no such job for this owner (other owners' jobs are not found either)
  kAlreadyExists,       ///< the request_id was used before with a different case
  kFailedPrecondition,  ///< the job's state does not allow the operation
  kResourceExhausted,   ///< the data directory's disk is full
  kInternal,            ///< SQLite or the file system failed
};

/// The gRPC spelling of a code: "INVALID_ARGUMENT", "NOT_FOUND", …
constexpr std::string_view error_code_name(ErrorCode c) {
  switch (c) {
    case ErrorCode::kInvalidArgument:
      return "INVALID_ARGUMENT";
    case ErrorCode::kNotFound:
      return "NOT_FOUND";
    case ErrorCode::kAlreadyExists:
      return "ALREADY_EXISTS";
    case ErrorCode::kFailedPrecondition:
      return "FAILED_PRECONDITION";
    case ErrorCode::kResourceExhausted:
      return "RESOURCE_EXHAUSTED";
    case ErrorCode::kInternal:
      return "INTERNAL";
  }
  return "UNKNOWN";
}

/// A failure: its code, a summary, and for kInvalidArgument every field at fault.
struct StoreError {
  ErrorCode code = ErrorCode::kInternal;
  std::string message;
  std::vector<FieldError> fields = {};

  /// "CODE: summary" and then one line "field: message" per field.
  std::string to_string() const {
    std::string s = std::string(error_code_name(code)) + ": " + message;
    for (const auto& f : fields) s += "\n  " + f.field + ": " + f.message;
    return s;
  }
  /// The engine's Error (the code folded into nothing), for code that only reports.
  Error to_error() const { return Error{message, fields}; }
};

/// A value or a StoreError.
template <typename T>
using StoreResult = Result<T, StoreError>;

/// Success or a StoreError, for operations without a value.
using StoreStatus = BasicStatus<StoreError>;

}  // namespace hotbed::server
