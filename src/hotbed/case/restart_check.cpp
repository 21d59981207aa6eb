#include "hotbed/case/restart_check.h"

#include <google/protobuf/text_format.h>

#include <algorithm>

#include "hotbed/case/case_json.h"
#include "hotbed/case/case_loader.h"

namespace hotbed::casefile {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::TextFormat;

bool may_change(const std::string& path) {
  return std::any_of(
      std::begin(kRestartMayChange), std::end(kRestartMayChange), [&](std::string_view allowed) {
        return path == allowed ||
               (path.size() > allowed.size() && path.compare(0, allowed.size(), allowed) == 0 &&
                path[allowed.size()] == '.');
      });
}

std::string value_text(const Message& m, const FieldDescriptor* f, int index) {
  std::string text;
  TextFormat::PrintFieldValueToString(m, f, index, &text);
  return text.size() > 80 ? text.substr(0, 77) + "..." : text;
}

// Appends each difference of two messages of one type, field paths under `prefix`.
void compare(const Message& a, const Message& b, const std::string& prefix,
             std::vector<FieldError>& out) {
  const auto& type = *a.GetDescriptor();
  const auto& ra = *a.GetReflection();
  const auto& rb = *b.GetReflection();
  for (int i = 0; i < type.field_count(); ++i) {
    const FieldDescriptor* f = type.field(i);
    const std::string path = prefix.empty() ? f->name() : prefix + "." + f->name();
    if (may_change(path)) continue;
    const bool message = f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE;
    if (!f->is_repeated()) {
      if (message) {
        compare(ra.GetMessage(a, f), rb.GetMessage(b, f), path, out);
      } else if (value_text(a, f, -1) != value_text(b, f, -1)) {
        out.push_back({path, "is " + value_text(a, f, -1) + ", the checkpoint's run had " +
                                 value_text(b, f, -1)});
      }
      continue;
    }
    const int n = ra.FieldSize(a, f), m = rb.FieldSize(b, f);
    if (n != m) {
      out.push_back({path, "has " + std::to_string(n) + " entries, the checkpoint's run had " +
                               std::to_string(m)});
      continue;
    }
    for (int k = 0; k < n; ++k) {
      const std::string at = path + "[" + std::to_string(k) + "]";
      if (message) {
        compare(ra.GetRepeatedMessage(a, f, k), rb.GetRepeatedMessage(b, f, k), at, out);
      } else if (value_text(a, f, k) != value_text(b, f, k)) {
        out.push_back({at, "is " + value_text(a, f, k) + ", the checkpoint's run had " +
                               value_text(b, f, k)});
      }
    }
  }
}

}  // namespace

std::vector<FieldError> restart_case_differences(const v1::CaseSpec& now,
                                                 std::string_view checkpoint_case_json,
                                                 const std::string& checkpoint) {
  // Both in their full form (every default written out), as the checkpoint stores its case.
  auto stored = parse_case(checkpoint_case_json, CaseFormat::kJson, checkpoint);
  if (!stored.ok())
    return {{"restart", checkpoint + ": its case does not parse: " + stored.error().message}};
  auto full = parse_case(case_to_json(now), CaseFormat::kJson, "the case");
  if (!full.ok()) return {{"restart", full.error().message}};
  std::vector<FieldError> out;
  compare(*full, *stored, "", out);
  return out;
}

}  // namespace hotbed::casefile
