#pragma once
// What the job store's files share (internal to the store): its errors as values, the checks
// of the fields callers pass, and the columns a job is read back with.

#include <SQLiteCpp/Column.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "server/queue/job_state.h"
#include "server/store/job_store.h"
#include "server/store/store_error.h"

namespace hotbed::server::store_detail {

constexpr std::size_t kMaxShortField = 256;  // request_id, name, label keys and values [bytes]

/// Unix time now [ms].
std::int64_t now_ms();

/// A value as it appears in messages: quoted, long ones cut.
std::string shown(std::string_view s);

/// INVALID_ARGUMENT naming each field; the summary names the field when there is one.
StoreError invalid(std::vector<FieldError> fields);
/// NOT_FOUND for job `id`.
StoreError not_found(const std::string& id);
/// FAILED_PRECONDITION with `message`.
StoreError precondition(std::string message);
/// INTERNAL: what the store was doing, and what failed.
StoreError internal(const std::string& what, const std::string& detail);

/// The state as the database spells it ("QUEUED", …).
std::string state_text(JobState s);

/// Appends a problem when `value` is longer than kMaxShortField.
void check_length(std::vector<FieldError>& errors, const std::string& field,
                  const std::string& value);
void check_owner(std::vector<FieldError>& errors, const std::string& owner);
void check_job_id(std::vector<FieldError>& errors, const std::string& id);
/// INVALID_ARGUMENT naming each bad field of an owner's call on job `id`; nullopt when fine.
std::optional<StoreError> check_owned_call(const std::string& owner, const std::string& id);
void check_labels(std::vector<FieldError>& errors, const std::string& field, const Labels& labels);

/// The labels as the JSON object of strings the jobs table keeps.
std::string labels_to_json(const Labels& labels);

/// Page tokens: "p" and the creation ordinal of the page's last job, in hex.
std::string encode_page_token(std::int64_t ord);
std::optional<std::int64_t> decode_page_token(const std::string& token);

/// Job columns in the order read_job() reads them; list() leaves the case out and reads the
/// ord after them, at index kJobColumnCount.
constexpr int kJobColumnCount = 22;
std::string job_columns(bool with_case);

/// The column's integer; nullopt when it is NULL.
std::optional<std::int64_t> optional_int(const SQLite::Column& c);

}  // namespace hotbed::server::store_detail
