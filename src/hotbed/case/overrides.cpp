#include "hotbed/case/overrides.h"

#include <google/protobuf/util/json_util.h>

#include <cctype>
#include <charconv>
#include <memory>

#include "hotbed/case/field_names.h"
#include "hotbed/case/json_reader.h"
#include "hotbed/case/json_schema_check.h"

namespace hotbed::casefile {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

struct Segment {
  std::string name;
  bool indexed = false;
  std::size_t index = 0;
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool is_name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Splits "a.b[2].c" into segments; returns false for anything else.
bool parse_path(std::string_view path, std::vector<Segment>& out) {
  std::size_t i = 0;
  while (true) {
    Segment seg;
    if (i >= path.size() || !is_name_start(path[i])) return false;
    while (i < path.size() && is_name_char(path[i])) seg.name += path[i++];
    if (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string_view::npos || close == i + 1) return false;
      const auto r = std::from_chars(path.data() + i + 1, path.data() + close, seg.index);
      if (r.ec != std::errc() || r.ptr != path.data() + close) return false;
      seg.indexed = true;
      i = close + 1;
    }
    out.push_back(std::move(seg));
    if (i == path.size()) return true;
    if (path[i] != '.') return false;
    ++i;
  }
}

// Copies element 0 of repeated scalar `f` in `from` into element `index` of `to` (appending
// when `index` is the size).
void copy_scalar_element(const Message& from, Message& to, const FieldDescriptor& f,
                         std::size_t index) {
  const Reflection& rf = *from.GetReflection();
  const Reflection& rt = *to.GetReflection();
  const bool append = static_cast<int>(index) == rt.FieldSize(to, &f);
  const int i = static_cast<int>(index);
  switch (f.cpp_type()) {
    case FieldDescriptor::CPPTYPE_INT32: {
      const auto v = rf.GetRepeatedInt32(from, &f, 0);
      append ? rt.AddInt32(&to, &f, v) : rt.SetRepeatedInt32(&to, &f, i, v);
      break;
    }
    case FieldDescriptor::CPPTYPE_INT64: {
      const auto v = rf.GetRepeatedInt64(from, &f, 0);
      append ? rt.AddInt64(&to, &f, v) : rt.SetRepeatedInt64(&to, &f, i, v);
      break;
    }
    case FieldDescriptor::CPPTYPE_UINT32: {
      const auto v = rf.GetRepeatedUInt32(from, &f, 0);
      append ? rt.AddUInt32(&to, &f, v) : rt.SetRepeatedUInt32(&to, &f, i, v);
      break;
    }
    case FieldDescriptor::CPPTYPE_UINT64: {
      const auto v = rf.GetRepeatedUInt64(from, &f, 0);
      append ? rt.AddUInt64(&to, &f, v) : rt.SetRepeatedUInt64(&to, &f, i, v);
      break;
    }
    case FieldDescriptor::CPPTYPE_DOUBLE: {
      const auto v = rf.GetRepeatedDouble(from, &f, 0);
      append ? rt.AddDouble(&to, &f, v) : rt.SetRepeatedDouble(&to, &f, i, v);
      break;
    }
    case FieldDescriptor::CPPTYPE_FLOAT: {
      const auto v = rf.GetRepeatedFloat(from, &f, 0);
      append ? rt.AddFloat(&to, &f, v) : rt.SetRepeatedFloat(&to, &f, i, v);
      break;
    }
    case FieldDescriptor::CPPTYPE_BOOL: {
      const auto v = rf.GetRepeatedBool(from, &f, 0);
      append ? rt.AddBool(&to, &f, v) : rt.SetRepeatedBool(&to, &f, i, v);
      break;
    }
    case FieldDescriptor::CPPTYPE_ENUM: {
      const auto v = rf.GetRepeatedEnumValue(from, &f, 0);
      append ? rt.AddEnumValue(&to, &f, v) : rt.SetRepeatedEnumValue(&to, &f, i, v);
      break;
    }
    case FieldDescriptor::CPPTYPE_STRING: {
      const auto v = rf.GetRepeatedString(from, &f, 0);
      append ? rt.AddString(&to, &f, v) : rt.SetRepeatedString(&to, &f, i, v);
      break;
    }
    case FieldDescriptor::CPPTYPE_MESSAGE:
      break;  // handled by the caller
  }
}

std::string as_list(const std::string& json) {
  std::string out = "[";
  out += json;
  out += "]";
  return out;
}

class Override {
 public:
  Override(std::string_view text, std::vector<FieldError>& errors) : text_(text), errors_(errors) {}

  void apply(Message& root) {
    const std::size_t eq = text_.find('=');
    if (eq == std::string_view::npos) {
      errors_.push_back(FieldError{std::string(trim(text_)), quoted() + "must be path=value"});
      return;
    }
    const std::string_view path = trim(text_.substr(0, eq));
    raw_value_ = std::string(trim(text_.substr(eq + 1)));
    std::vector<Segment> segments;
    if (!parse_path(path, segments)) {
      fail(std::string(path),
           "the path must look like gas.inlet_temperature_k or "
           "particles.species[1].count");
      return;
    }
    Message* message = &root;
    std::string done;
    for (std::size_t i = 0; i < segments.size(); ++i) {
      const Segment& seg = segments[i];
      const Descriptor& type = *message->GetDescriptor();
      const Reflection& r = *message->GetReflection();
      const FieldDescriptor* f = find_field(type, seg.name);
      if (!f) {
        fail(join_path(done, seg.name), (done.empty() ? std::string("the case") : done) +
                                            " has no field '" + seg.name + "'" +
                                            suggest_field(type, seg.name));
        return;
      }
      std::string here = join_path(done, f->name());
      const bool last = i + 1 == segments.size();
      const bool is_message = f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE;
      if (seg.indexed) {
        if (!f->is_repeated()) {
          fail(here, here + " is not a list; drop the [" + std::to_string(seg.index) + "]");
          return;
        }
        const auto size = static_cast<std::size_t>(r.FieldSize(*message, f));
        if (seg.index > size) {
          fail(here, "index " + std::to_string(seg.index) + " is out of range: " + here + " has " +
                         std::to_string(size) + " elements (index " + std::to_string(size) +
                         " appends one)");
          return;
        }
        here = index_path(here, seg.index);
        if (last) {
          set_element(*message, *f, seg.index, here);
          return;
        }
        if (!is_message) {
          fail(here, here + " is a value and has no fields");
          return;
        }
        message = seg.index == size
                      ? r.AddMessage(message, f)
                      : r.MutableRepeatedMessage(message, f, static_cast<int>(seg.index));
      } else {
        if (last) {
          set_field(*message, *f, here);
          return;
        }
        if (f->is_repeated()) {
          fail(here, here + " is a list; pick an element, e.g. " + here + "[0]");
          return;
        }
        if (!is_message) {
          fail(here, here + " is a value and has no fields");
          return;
        }
        message = r.MutableMessage(message, f);
      }
      done = std::move(here);
    }
  }

 private:
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
  std::string quoted() const {
    std::string out = "'";
    out += trim(text_);
    out += "': ";
    return out;
  }

  void fail(const std::string& field, const std::string& message) {
    errors_.push_back(FieldError{field, quoted() + message});
  }

  // The value as JSON. Strings may be written without quotes, enum values by their short
  // name in any case.
  JsonValue value_for(const FieldDescriptor& f) const {
    Result<JsonValue> parsed = parse_json(raw_value_);
    JsonValue v;
    if (parsed) v = std::move(*parsed);
    const bool textual = f.cpp_type() == FieldDescriptor::CPPTYPE_STRING ||
                         f.cpp_type() == FieldDescriptor::CPPTYPE_ENUM;
    const bool keep =
        parsed &&
        (v.kind == JsonValue::Kind::kString ||
         (f.cpp_type() == FieldDescriptor::CPPTYPE_ENUM && v.kind == JsonValue::Kind::kNumber) ||
         v.kind == JsonValue::Kind::kNull ||
         (f.is_repeated() && v.kind == JsonValue::Kind::kArray));
    if (!parsed || (textual && !keep)) {
      v = JsonValue{};
      v.kind = JsonValue::Kind::kString;
      v.text = raw_value_;
    }
    if (f.cpp_type() == FieldDescriptor::CPPTYPE_ENUM && v.kind == JsonValue::Kind::kString) {
      if (const auto* e = find_enum_value_loosely(*f.enum_type(), v.text)) v.text = e->name();
    }
    return v;
  }

  // Parses `{"name": json}` into a fresh message of `owner`'s type.
  std::unique_ptr<Message> parse_wrapped(const Message& owner, const FieldDescriptor& f,
                                         const std::string& json, const std::string& path) {
    std::unique_ptr<Message> temp(owner.New());
    std::string wrapped = "{";
    wrapped += json_quote(f.name());
    wrapped += ":";
    wrapped += json;
    wrapped += "}";
    const auto status = google::protobuf::util::JsonStringToMessage(wrapped, temp.get());
    if (!status.ok()) {
      fail(path, std::string(status.message()));
      return nullptr;
    }
    return temp;
  }

  bool checked(const std::vector<FieldError>& problems) {
    for (const FieldError& e : problems)
      errors_.push_back(FieldError{e.field, quoted() + e.message});
    return problems.empty();
  }

  void set_field(Message& owner, const FieldDescriptor& f, const std::string& path) {
    const JsonValue v = value_for(f);
    if (v.kind == JsonValue::Kind::kNull) {
      owner.GetReflection()->ClearField(&owner, &f);
      return;
    }
    std::vector<FieldError> problems;
    check_json_field(v, f, path, false, problems);
    if (!checked(problems)) return;
    std::unique_ptr<Message> temp = parse_wrapped(owner, f, write_json(v), path);
    if (!temp) return;
    owner.GetReflection()->SwapFields(temp.get(), &owner, {&f});
  }

  void set_element(Message& owner, const FieldDescriptor& f, std::size_t index,
                   const std::string& path) {
    const JsonValue v = value_for(f);
    std::vector<FieldError> problems;
    if (v.kind == JsonValue::Kind::kNull) {
      fail(path, "null cannot stand for a list element");
      return;
    }
    check_json_element(v, f, path, false, problems);
    if (!checked(problems)) return;
    std::unique_ptr<Message> temp = parse_wrapped(owner, f, as_list(write_json(v)), path);
    if (!temp) return;
    const Reflection& r = *owner.GetReflection();
    if (f.cpp_type() != FieldDescriptor::CPPTYPE_MESSAGE) {
      copy_scalar_element(*temp, owner, f, index);
      return;
    }
    const bool append = static_cast<int>(index) == r.FieldSize(owner, &f);
    Message* target = append ? r.AddMessage(&owner, &f)
                             : r.MutableRepeatedMessage(&owner, &f, static_cast<int>(index));
    target->CopyFrom(temp->GetReflection()->GetRepeatedMessage(*temp, &f, 0));
  }

  std::string_view text_;
  std::string raw_value_;
  std::vector<FieldError>& errors_;
};

Status apply_all(v1::CaseSpec& spec, const std::vector<std::string_view>& overrides) {
  try {
    v1::CaseSpec changed = spec;
    std::vector<FieldError> errors;
    for (const std::string_view o : overrides) Override(o, errors).apply(changed);
    if (!errors.empty()) {
      const std::size_t n = errors.size();
      return Error{n == 1 ? "bad --set override" : std::to_string(n) + " bad --set overrides",
                   std::move(errors)};
    }
    spec.Swap(&changed);
    return {};
  } catch (const std::exception& e) {
    return Error{std::string("bad --set override: ") + e.what()};
  }
}

}  // namespace

Status apply_override(v1::CaseSpec& spec, std::string_view override_text) {
  return apply_all(spec, {override_text});
}

Status apply_overrides(v1::CaseSpec& spec, const std::vector<std::string>& overrides) {
  return apply_all(spec, std::vector<std::string_view>(overrides.begin(), overrides.end()));
}

}  // namespace hotbed::casefile
