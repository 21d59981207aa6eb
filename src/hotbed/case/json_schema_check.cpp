#include "hotbed/case/json_schema_check.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <set>

#include "hotbed/case/field_names.h"

namespace hotbed::casefile {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::FieldDescriptor;
using Kind = JsonValue::Kind;

std::string position(int line, int column, bool with_positions) {
  if (!with_positions) return "";
  return " (line " + std::to_string(line) + ", column " + std::to_string(column) + ")";
}

std::string position(const JsonValue& v, bool with_positions) {
  return position(v.line, v.column, with_positions);
}

std::string got(const JsonValue& v) {
  switch (v.kind) {
    case Kind::kNumber:
      return v.text;
    case Kind::kString:
      return json_quote(v.text);
    case Kind::kBool:
      return v.boolean ? "true" : "false";
    default:
      return json_kind_name(v.kind);
  }
}

struct IntegerRange {
  long double lo;
  long double hi;
};

IntegerRange range_of(FieldDescriptor::CppType type) {
  switch (type) {
    case FieldDescriptor::CPPTYPE_INT32:
      return {std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max()};
    case FieldDescriptor::CPPTYPE_UINT32:
      return {0, std::numeric_limits<std::uint32_t>::max()};
    case FieldDescriptor::CPPTYPE_INT64:
      return {static_cast<long double>(std::numeric_limits<std::int64_t>::min()),
              static_cast<long double>(std::numeric_limits<std::int64_t>::max())};
    default:
      return {0, static_cast<long double>(std::numeric_limits<std::uint64_t>::max())};
  }
}

std::string format_bound(long double v) {
  if (v < 0) return std::to_string(static_cast<long long>(v));
  return std::to_string(static_cast<unsigned long long>(v));
}

// An integer given as a number, or for 64-bit fields also as a string of digits (the proto
// JSON form). Returns the problem, or "" when the value fits the field.
std::string integer_problem(const JsonValue& v, const FieldDescriptor& field) {
  const bool wide = field.cpp_type() == FieldDescriptor::CPPTYPE_INT64 ||
                    field.cpp_type() == FieldDescriptor::CPPTYPE_UINT64;
  if (v.kind != Kind::kNumber && !(wide && v.kind == Kind::kString)) {
    return "expected an integer, got " + got(v);
  }
  const std::string& text = v.text;
  long double value = 0;
  if (text.find_first_of(".eE") == std::string::npos) {
    const bool negative = !text.empty() && text[0] == '-';
    const char* first = text.data();
    const char* last = text.data() + text.size();
    std::from_chars_result r{};
    if (negative) {
      std::int64_t i = 0;
      r = std::from_chars(first, last, i);
      value = static_cast<long double>(i);
    } else {
      std::uint64_t u = 0;
      r = std::from_chars(first, last, u);
      value = static_cast<long double>(u);
    }
    if (r.ec == std::errc::result_out_of_range) {
      value = negative ? -std::numeric_limits<long double>::infinity()
                       : std::numeric_limits<long double>::infinity();
    } else if (r.ec != std::errc() || r.ptr != last || text.empty()) {
      return "expected an integer, got " + got(v);
    }
  } else {
    if (v.kind == Kind::kString || !std::isfinite(v.number) || std::floor(v.number) != v.number) {
      return "expected an integer, got " + got(v);
    }
    value = v.number;
  }
  const IntegerRange range = range_of(field.cpp_type());
  if (value < range.lo || value > range.hi) {
    return "must be an integer in [" + format_bound(range.lo) + ", " + format_bound(range.hi) +
           "], got " + got(v);
  }
  return "";
}

void check_element(const JsonValue& v, const FieldDescriptor& field, const std::string& path,
                   bool with_positions, bool in_list, std::vector<FieldError>& errors) {
  const auto fail = [&](const std::string& message) {
    errors.push_back(FieldError{path, message + position(v, with_positions)});
  };
  if (v.kind == Kind::kNull) {
    if (in_list) fail("null is not allowed in a list");
    return;
  }
  switch (field.cpp_type()) {
    case FieldDescriptor::CPPTYPE_MESSAGE:
      check_json_message(v, *field.message_type(), path, with_positions, errors);
      return;
    case FieldDescriptor::CPPTYPE_BOOL:
      if (v.kind != Kind::kBool) fail("expected true or false, got " + got(v));
      return;
    case FieldDescriptor::CPPTYPE_STRING:
      if (v.kind != Kind::kString) fail("expected a string, got " + got(v));
      return;
    case FieldDescriptor::CPPTYPE_DOUBLE:
    case FieldDescriptor::CPPTYPE_FLOAT:
      if (v.kind != Kind::kNumber) fail("expected a number, got " + got(v));
      return;
    case FieldDescriptor::CPPTYPE_ENUM: {
      const auto& type = *field.enum_type();
      if (v.kind == Kind::kString) {
        if (!find_enum_value(type, v.text)) {
          fail("unknown value " + json_quote(v.text) + "; expected one of " +
               enum_value_names(type));
        }
      } else if (v.kind == Kind::kNumber) {
        // proto3 enums are open: any int32 parses; to_params() refuses values it does not know
        if (v.text.find_first_of(".eE") != std::string::npos || std::abs(v.number) > 2147483647.0) {
          fail("expected one of " + enum_value_names(type) + ", got " + got(v));
        }
      } else {
        fail("expected one of " + enum_value_names(type) + ", got " + got(v));
      }
      return;
    }
    default: {
      const std::string problem = integer_problem(v, field);
      if (!problem.empty()) fail(problem);
      return;
    }
  }
}

}  // namespace

void check_json_message(const JsonValue& value, const Descriptor& type, const std::string& path,
                        bool with_positions, std::vector<FieldError>& errors) {
  if (value.kind != Kind::kObject) {
    errors.push_back(FieldError{
        path, "expected an object, got " + got(value) + position(value, with_positions)});
    return;
  }
  std::set<const FieldDescriptor*> seen;
  for (const JsonMember& member : value.members) {
    const FieldDescriptor* field = find_field(type, member.key);
    if (!field) {
      errors.push_back(FieldError{join_path(path, member.key),
                                  "unknown field" + suggest_field(type, member.key) +
                                      position(member.line, member.column, with_positions)});
      continue;
    }
    const std::string child = join_path(path, field->name());
    if (!seen.insert(field).second) {
      errors.push_back(FieldError{
          child, "is given twice" + position(member.line, member.column, with_positions)});
      continue;
    }
    check_json_field(member.value, *field, child, with_positions, errors);
  }
}

void check_json_field(const JsonValue& value, const FieldDescriptor& field, const std::string& path,
                      bool with_positions, std::vector<FieldError>& errors) {
  if (value.kind == Kind::kNull || !field.is_repeated()) {
    check_element(value, field, path, with_positions, false, errors);
    return;
  }
  if (value.kind != Kind::kArray) {
    errors.push_back(
        FieldError{path, "expected a list, got " + got(value) + position(value, with_positions)});
    return;
  }
  for (std::size_t i = 0; i < value.items.size(); ++i) {
    check_element(value.items[i], field, index_path(path, i), with_positions, true, errors);
  }
}

void check_json_element(const JsonValue& value, const FieldDescriptor& field,
                        const std::string& path, bool with_positions,
                        std::vector<FieldError>& errors) {
  check_element(value, field, path, with_positions, field.is_repeated(), errors);
}

}  // namespace hotbed::casefile
