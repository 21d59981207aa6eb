#include "hotbed/case/utf8_fields.h"

#include <string>

#include "hotbed/core/utf8.h"

namespace hotbed::casefile {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;

void check_text(const std::string& path, const std::string& text, std::vector<FieldError>& out) {
  if (const auto bad = first_invalid_utf8(text))
    out.push_back({path, "is not UTF-8 text (byte " + std::to_string(*bad) + " of " +
                             std::to_string(text.size()) + ")"});
}

void walk(const Message& m, const std::string& prefix, std::vector<FieldError>& out) {
  const auto& reflection = *m.GetReflection();
  std::vector<const FieldDescriptor*> fields;
  reflection.ListFields(m, &fields);
  for (const FieldDescriptor* f : fields) {
    const std::string path = prefix.empty() ? f->name() : prefix + "." + f->name();
    const bool text = f->type() == FieldDescriptor::TYPE_STRING;
    const bool message = f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE;
    if (!text && !message) continue;
    if (!f->is_repeated()) {
      if (text) check_text(path, reflection.GetString(m, f), out);
      if (message) walk(reflection.GetMessage(m, f), path, out);
      continue;
    }
    for (int i = 0; i < reflection.FieldSize(m, f); ++i) {
      const std::string at = path + "[" + std::to_string(i) + "]";
      if (text) check_text(at, reflection.GetRepeatedString(m, f, i), out);
      if (message) walk(reflection.GetRepeatedMessage(m, f, i), at, out);
    }
  }
}

}  // namespace

std::vector<FieldError> utf8_field_errors(const Message& message) {
  std::vector<FieldError> out;
  walk(message, "", out);
  return out;
}

}  // namespace hotbed::casefile
