#include "hotbed/params/field_checks.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace hotbed::params {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string format_approx(double value, int digits) {
  if (!std::isfinite(value)) return format_number(value);
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.*g", digits, value);
  return buffer;
}

void FieldChecks::fail(std::string_view field, std::string message) {
  errors_.push_back(FieldError{std::string(field), std::move(message)});
}

bool FieldChecks::finite(std::string_view field, double value) {
  if (std::isfinite(value)) return true;
  fail(field, "must be finite, got " + format_number(value));
  return false;
}

bool FieldChecks::positive(std::string_view field, double value) {
  if (!finite(field, value)) return false;
  if (value > 0.0) return true;
  fail(field, "must be > 0, got " + format_number(value));
  return false;
}

bool FieldChecks::non_negative(std::string_view field, double value) {
  if (!finite(field, value)) return false;
  if (value >= 0.0) return true;
  fail(field, "must be >= 0, got " + format_number(value));
  return false;
}

bool FieldChecks::in_interval(std::string_view field, double value, double lo, double hi,
                              bool lo_open, bool hi_open) {
  const bool above = lo_open ? value > lo : value >= lo;
  const bool below = hi_open ? value < hi : value <= hi;
  if (std::isfinite(value) && above && below) return true;
  fail(field, std::string("must be in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " +
                  format_number(hi) + (hi_open ? ")" : "]") + ", got " + format_number(value));
  return false;
}

bool FieldChecks::at_least(std::string_view field, long long value, long long min) {
  if (value >= min) return true;
  fail(field, "must be >= " + std::to_string(min) + ", got " + std::to_string(value));
  return false;
}

}  // namespace hotbed::params
