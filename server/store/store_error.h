#pragma once
// Errors of the server's parts as values, each with a code the service maps one to one onto a
// gRPC status (STYLE.md §5). Like hotbed::Result, nothing here throws across the API.

#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "hotbed/core/error.h"

namespace hotbed::server {

/// The kind of failure, named after the gRPC status the service answers with.
enum class ErrorCode {
  kInvalidArgument,     ///< a bad input; `fields` names each one and its value
  kNotFound,            ///< no such job for this owner (other owners' jobs are not found either)
  kAlreadyExists,       ///< the request_id was used before with a different case
  kFailedPrecondition,  ///< the job's state does not allow the operation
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

/// A value or a StoreError; the same interface as hotbed::Result.
template <typename T>
class StoreResult {
 public:
  StoreResult(T value) : state_(std::move(value)) {}           // NOLINT: implicit by design
  StoreResult(StoreError error) : state_(std::move(error)) {}  // NOLINT: implicit by design
  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }
  T& value() { return std::get<T>(state_); }
  const T& value() const { return std::get<T>(state_); }
  T& operator*() { return value(); }
  const T& operator*() const { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  const StoreError& error() const { return std::get<StoreError>(state_); }

 private:
  std::variant<T, StoreError> state_;
};

/// Success or a StoreError, for operations without a value.
class StoreStatus {
 public:
  StoreStatus() = default;
  StoreStatus(StoreError e) : error_(std::move(e)), ok_(false) {}  // NOLINT: implicit by design
  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const StoreError& error() const { return error_; }

 private:
  StoreError error_;
  bool ok_ = true;
};

}  // namespace hotbed::server
