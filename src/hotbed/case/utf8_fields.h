#pragma once
// Every string field of a case must be UTF-8 text, or protobuf cannot send it: a server would
// not even see the request. The check names each field at fault (its path in the case, e.g.
// "name" or "particles.file.content") and the byte where the text breaks.

#include <google/protobuf/message.h>

#include <vector>

#include "hotbed/core/error.h"

namespace hotbed::casefile {

/// One FieldError per string field (repeated ones by index) that is not well-formed UTF-8.
std::vector<FieldError> utf8_field_errors(const google::protobuf::Message& message);

}  // namespace hotbed::casefile
