// The job store's shared helpers: errors, field checks, labels as JSON, page tokens, columns.

#include "server/store/store_support.h"

#include <charconv>
#include <chrono>
#include <cstdio>
#include <system_error>
#include <utility>

#include "hotbed/core/json_quote.h"

namespace hotbed::server::store_detail {
namespace {

// JSON string literal of arbitrary bytes (control characters escaped, the rest kept as is).
void append_json_string(std::string& out, const std::string& s) { out += json_quote(s); }

}  // namespace

std::int64_t now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string shown(std::string_view s) {
  constexpr std::size_t kShown = 64;
  std::string out = "\"";
  out += s.substr(0, kShown);
  if (s.size() > kShown) out += "...";
  return out + "\"";
}

StoreError invalid(std::vector<FieldError> fields) {
  std::string message = "invalid argument";
  if (fields.size() == 1) message += ": " + fields[0].field + " " + fields[0].message;
  return StoreError{ErrorCode::kInvalidArgument, std::move(message), std::move(fields)};
}

StoreError not_found(const std::string& id) {
  return StoreError{ErrorCode::kNotFound, "job " + shown(id) + " not found"};
}

StoreError precondition(std::string message) {
  return StoreError{ErrorCode::kFailedPrecondition, std::move(message)};
}

StoreError internal(const std::string& what, const std::string& detail) {
  return StoreError{ErrorCode::kInternal, "job store: " + what + ": " + detail};
}

std::string state_text(JobState s) { return std::string(job_state_name(s)); }

void check_length(std::vector<FieldError>& errors, const std::string& field,
                  const std::string& value) {
  if (value.size() > kMaxShortField) {
    errors.push_back({field, "must be at most " + std::to_string(kMaxShortField) + " bytes, got " +
                                 std::to_string(value.size()) + " bytes " + shown(value)});
  }
}

void check_owner(std::vector<FieldError>& errors, const std::string& owner) {
  if (owner.empty()) errors.push_back({"owner", "must not be empty, got \"\""});
  check_length(errors, "owner", owner);
}

void check_job_id(std::vector<FieldError>& errors, const std::string& id) {
  if (!is_job_id(id)) {
    errors.push_back({"job_id", "must be \"j-\" and 16 lowercase hex digits, got " + shown(id)});
  }
}

std::optional<StoreError> check_owned_call(const std::string& owner, const std::string& id) {
  std::vector<FieldError> errors;
  check_owner(errors, owner);
  check_job_id(errors, id);
  if (errors.empty()) return std::nullopt;
  return invalid(std::move(errors));
}

void check_labels(std::vector<FieldError>& errors, const std::string& field, const Labels& labels) {
  for (const auto& [key, value] : labels) {
    const std::string at = field + "[" + shown(key) + "]";
    if (key.empty()) errors.push_back({field, "keys must not be empty, got \"\""});
    check_length(errors, at + " key", key);
    check_length(errors, at, value);
  }
}

std::string labels_to_json(const Labels& labels) {
  std::string out = "{";
  for (const auto& [key, value] : labels) {
    if (out.size() > 1) out += ',';
    append_json_string(out, key);
    out += ':';
    append_json_string(out, value);
  }
  return out + "}";
}

std::string encode_page_token(std::int64_t ord) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "p%llx", static_cast<unsigned long long>(ord));
  return buf;
}

std::optional<std::int64_t> decode_page_token(const std::string& token) {
  if (token.size() < 2 || token.size() > 17 || token[0] != 'p') return std::nullopt;
  std::uint64_t ord = 0;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data() + 1, end, ord, 16);
  if (ec != std::errc() || ptr != end || ord > INT64_MAX) return std::nullopt;
  return static_cast<std::int64_t>(ord);
}

std::string job_columns(bool with_case) {
  return std::string("id, request_id, owner, name, labels, state, ") +
         (with_case ? "case_json" : "''") +
         ", case_hash, created_ms, started_ms, ended_ms, message, error, step, total_steps, "
         "simulated_time_s, end_time_s, attempts, cancel_requested, executor_job_id, "
         "executor_node, "
         "particle_steps_per_s";
}

std::optional<std::int64_t> optional_int(const SQLite::Column& c) {
  if (c.isNull()) return std::nullopt;
  return c.getInt64();
}

}  // namespace hotbed::server::store_detail
