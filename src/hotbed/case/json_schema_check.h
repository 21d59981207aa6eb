#pragma once
// Checks a JSON tree against a message type before protobuf parses it, so that a case file's
// unknown fields and mistyped values are all reported at once, each with its full path
// ("particles.species[1].count") and, for files, its line and column.

#include <google/protobuf/descriptor.h>

#include <cstdint>
#include <string>
#include <vector>

#include "hotbed/case/json_reader.h"
#include "hotbed/core/error.h"

namespace hotbed::casefile {

/// Appends every problem of `value` read as a message of `type` to `errors`. Field names may
/// be the proto names or the lowerCamel JSON names. `path` names `value` itself ("" at the
/// top); `with_positions` adds " (line L, column C)" to each message.
void check_json_message(const JsonValue& value, const google::protobuf::Descriptor& type,
                        const std::string& path, bool with_positions,
                        std::vector<FieldError>& errors);

/// The same for the whole value of `field` (a list when the field is repeated).
void check_json_field(const JsonValue& value, const google::protobuf::FieldDescriptor& field,
                      const std::string& path, bool with_positions,
                      std::vector<FieldError>& errors);

/// The same for one element of `field` (the field itself when it is not repeated).
void check_json_element(const JsonValue& value, const google::protobuf::FieldDescriptor& field,
                        const std::string& path, bool with_positions,
                        std::vector<FieldError>& errors);

}  // namespace hotbed::casefile
