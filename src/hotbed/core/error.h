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

/// A value or an error (an Error, or another error type such as the server store's).
template <typename T, typename E = Error>
class Result {
 public:
  Result(T value) : state_(std::move(value)) {}  // NOLINT: implicit by design
  Result(E error) : state_(std::move(error)) {}  // NOLINT: implicit by design
  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }
  T& value() { return std::get<T>(state_); }
  const T& value() const { return std::get<T>(state_); }
  T& operator*() { return value(); }
  const T& operator*() const { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  const E& error() const { return std::get<E>(state_); }

 private:
  std::variant<T, E> state_;
};

/// Success or an error, for operations without a value.
template <typename E>
class BasicStatus {
 public:
  BasicStatus() = default;
  BasicStatus(E e) : error_(std::move(e)), ok_(false) {}  // NOLINT: implicit by design
  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const E& error() const { return error_; }

 private:
  E error_;
  bool ok_ = true;
};

/// Success or an Error.
using Status = BasicStatus<Error>;

}  // namespace hotbed
