#pragma once
// Checks protobuf text format against a message type before protobuf parses it. The protobuf
// parser stops at the first unknown field; this walk reports every unknown field and mistyped
// value at once, each with its full path ("particles.species[1].count"), line and column.

#include <google/protobuf/descriptor.h>

#include <string_view>
#include <vector>

#include "hotbed/core/error.h"

namespace hotbed::casefile {

/// Appends every unknown field and mistyped value of `text`, read as a message of `type`, to
/// `errors`. Returns false when the text is too malformed to walk to its end; the protobuf
/// parser then names the syntax error.
bool check_text_message(std::string_view text, const google::protobuf::Descriptor& type,
                        std::vector<FieldError>& errors);

}  // namespace hotbed::casefile
