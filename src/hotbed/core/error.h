#pragma once
// Errors as values: the engine never throws across its API and never exits the process.

#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace hotbed {

/// One problem with an input, named by where it is (`contact.restitution`) and what is wrong.
struct FieldError {
  std::string field;    ///< proto field path, e.g. "particles.species[1].diameter_m"
  std::string message;  ///< e.g. "must be in (0, 1], got 1.7"
};

/// A failure: a summary plus, for input problems, every field at fault.
struct Error {
  std::string message;
  std::vector<FieldError> fields = {};

  /// All field errors as lines "field: message" after the summary.
  std::string to_string() const {
    std::string s = message;
    for (const auto& f : fields) s += "\n  " + f.field + ": " + f.message;
    return s;
  }
};

/// A value or an Error.
template <typename T>
class Result {
 public:
  Result(T value) : state_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : state_(std::move(error)) {}  // NOLINT: implicit by design
  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }
  T& value() { return std::get<T>(state_); }
  const T& value() const { return std::get<T>(state_); }
  T& operator*() { return value(); }
  const T& operator*() const { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  const Error& error() const { return std::get<Error>(state_); }

 private:
  std::variant<T, Error> state_;
};

/// Success or an Error, for operations without a value.
struct Status {
  Status() = default;
  Status(Error e) : error_(std::move(e)), ok_(false) {}  // NOLINT: implicit by design
  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const Error& error() const { return error_; }

 private:
  Error error_;
  bool ok_ = true;
};

}  // namespace hotbed
