#pragma once
// A JSON document as a tree that remembers where each value and key starts, so that a case
// file's problems can be named by line and column. Used by the case loader and the overrides;
// protobuf's own JSON parser then builds the message from the same text.

#include <string>
#include <string_view>
#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/core/json_quote.h"

namespace hotbed::casefile {

struct JsonMember;

/// One JSON value (RFC 8259).
struct JsonValue {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };

  Kind kind = Kind::kNull;
  bool boolean = false;
  double number = 0.0;              ///< a number's value
  std::string text;                 ///< a string's contents, or a number's literal as written
  std::vector<JsonValue> items;     ///< an array's elements
  std::vector<JsonMember> members;  ///< an object's members, in the order written
  int line = 0;                     ///< where the value starts, 1-based
  int column = 0;                   ///< 1-based, in bytes
};

/// One `"key": value` of an object.
struct JsonMember {
  std::string key;
  int line = 0;  ///< where the key starts, 1-based
  int column = 0;
  JsonValue value;
};

/// "a number", "an object", … for messages.
const char* json_kind_name(JsonValue::Kind kind);

/// Parses one JSON document. On failure the Error's message is "line L, column C: what".
Result<JsonValue> parse_json(std::string_view text);

/// `value` as compact JSON text; numbers keep the literal they were written with.
std::string write_json(const JsonValue& value);

}  // namespace hotbed::casefile
