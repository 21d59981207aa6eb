#pragma once
// Range rules shared by the case conversion and the validator, worded the house way
// ("must be in (0, 1], got 1.7"), so that every part names a bad value alike.

#include <string>
#include <string_view>
#include <vector>

#include "hotbed/core/error.h"

namespace hotbed::params {

/// Upper bounds on what a case can mean, beyond which a value is a typo that would only fail
/// mid-run as a non-finite field: the bed's width, thickness and height [m], and each
/// component of the gravitational acceleration [m/s²] (100 g).
inline constexpr double kMaxBedSize = 100.0;
inline constexpr double kMaxAcceleration = 1000.0;

/// The shortest text that reads back as the same number: "1.7", "5e-07", "800", "nan".
std::string format_number(double value);

/// `value` to `digits` significant digits, for derived quantities in messages: "3.9e-05".
std::string format_approx(double value, int digits = 3);

/// Appends a FieldError for each value that breaks a rule. NaN and infinities break every
/// rule on a real number. Each check returns whether the value passed.
class FieldChecks {
 public:
  explicit FieldChecks(std::vector<FieldError>& errors) : errors_(errors) {}

  /// Records `message` against `field`.
  void fail(std::string_view field, std::string message);

  bool finite(std::string_view field, double value);
  bool positive(std::string_view field, double value);      ///< finite and > 0
  bool non_negative(std::string_view field, double value);  ///< finite and >= 0
  /// finite and inside the interval; `*_open` excludes that end: "(0, 1]".
  bool in_interval(std::string_view field, double value, double lo, double hi, bool lo_open,
                   bool hi_open);
  /// An integer of at least `min`.
  bool at_least(std::string_view field, long long value, long long min);

 private:
  std::vector<FieldError>& errors_;
};

}  // namespace hotbed::params
