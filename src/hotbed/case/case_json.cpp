#include "hotbed/case/case_json.h"

#include <cmath>
#include <string>
#include <vector>

#include "hotbed/case/json_reader.h"
#include "hotbed/case/to_params.h"
#include "hotbed/params/field_checks.h"

namespace hotbed::casefile {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

// Written by hand rather than with protobuf's printer, which in 3.21 moves every `optional`
// field behind the others and prints 64-bit integers as strings: a stored case should read
// like the schema, field by field in declaration order.
class JsonWriter {
 public:
  std::string write(const Message& m) {
    message(m, 0);
    out_ += "\n";
    return std::move(out_);
  }

 private:
  void indent(int depth) { out_.append(2 * static_cast<std::size_t>(depth), ' '); }

  void number(double v) {
    if (std::isfinite(v)) {
      out_ += params::format_number(v);
    } else {
      out_ += std::isnan(v) ? "\"NaN\"" : v > 0 ? "\"Infinity\"" : "\"-Infinity\"";
    }
  }

  void value(const Message& m, const FieldDescriptor& f, int index, int depth) {
    const Reflection& r = *m.GetReflection();
    const bool rep = f.is_repeated();
    switch (f.cpp_type()) {
      case FieldDescriptor::CPPTYPE_INT32:
        out_ += std::to_string(rep ? r.GetRepeatedInt32(m, &f, index) : r.GetInt32(m, &f));
        break;
      case FieldDescriptor::CPPTYPE_INT64:
        out_ += std::to_string(rep ? r.GetRepeatedInt64(m, &f, index) : r.GetInt64(m, &f));
        break;
      case FieldDescriptor::CPPTYPE_UINT32:
        out_ += std::to_string(rep ? r.GetRepeatedUInt32(m, &f, index) : r.GetUInt32(m, &f));
        break;
      case FieldDescriptor::CPPTYPE_UINT64:
        out_ += std::to_string(rep ? r.GetRepeatedUInt64(m, &f, index) : r.GetUInt64(m, &f));
        break;
      case FieldDescriptor::CPPTYPE_DOUBLE:
        number(rep ? r.GetRepeatedDouble(m, &f, index) : r.GetDouble(m, &f));
        break;
      case FieldDescriptor::CPPTYPE_FLOAT:
        number(rep ? r.GetRepeatedFloat(m, &f, index) : r.GetFloat(m, &f));
        break;
      case FieldDescriptor::CPPTYPE_BOOL:
        out_ += (rep ? r.GetRepeatedBool(m, &f, index) : r.GetBool(m, &f)) ? "true" : "false";
        break;
      case FieldDescriptor::CPPTYPE_STRING:
        out_ += json_quote(rep ? r.GetRepeatedString(m, &f, index) : r.GetString(m, &f));
        break;
      case FieldDescriptor::CPPTYPE_ENUM: {
        const int v = rep ? r.GetRepeatedEnumValue(m, &f, index) : r.GetEnumValue(m, &f);
        const auto* e = f.enum_type()->FindValueByNumber(v);
        out_ += e ? json_quote(e->name()) : std::to_string(v);
        break;
      }
      case FieldDescriptor::CPPTYPE_MESSAGE:
        message(rep ? r.GetRepeatedMessage(m, &f, index) : r.GetMessage(m, &f), depth);
        break;
    }
  }

  // A few plain values, such as a Vector3, read best on one line.
  static bool is_flat(const std::vector<const FieldDescriptor*>& fields) {
    if (fields.size() > 3) return false;
    for (const FieldDescriptor* f : fields) {
      if (f->is_repeated() || f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE ||
          f->cpp_type() == FieldDescriptor::CPPTYPE_STRING) {
        return false;
      }
    }
    return true;
  }

  void message(const Message& m, int depth) {
    const Reflection& r = *m.GetReflection();
    const auto& type = *m.GetDescriptor();
    std::vector<const FieldDescriptor*> fields;
    for (int i = 0; i < type.field_count(); ++i) {
      const FieldDescriptor* f = type.field(i);
      // Unset messages and unset optional scalars stay absent: absence has a meaning.
      if (f->is_repeated() || !f->has_presence() || r.HasField(m, f)) fields.push_back(f);
    }
    if (fields.empty()) {
      out_ += "{}";
      return;
    }
    if (is_flat(fields)) {
      out_ += "{";
      for (std::size_t i = 0; i < fields.size(); ++i) {
        out_ += (i > 0 ? ", " : "") + json_quote(fields[i]->name()) + ": ";
        value(m, *fields[i], 0, depth);
      }
      out_ += "}";
      return;
    }
    out_ += "{\n";
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const FieldDescriptor& f = *fields[i];
      indent(depth + 1);
      out_ += json_quote(f.name()) + ": ";
      if (f.is_repeated()) {
        const int n = r.FieldSize(m, &f);
        const bool one_per_line = f.cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE;
        out_ += "[";
        for (int k = 0; k < n; ++k) {
          if (one_per_line) {
            out_ += k == 0 ? "\n" : ",\n";
            indent(depth + 2);
          } else if (k > 0) {
            out_ += ", ";
          }
          value(m, f, k, depth + 2);
        }
        if (one_per_line && n > 0) {
          out_ += "\n";
          indent(depth + 1);
        }
        out_ += "]";
      } else {
        value(m, f, 0, depth + 1);
      }
      out_ += i + 1 < fields.size() ? ",\n" : "\n";
    }
    indent(depth);
    out_ += "}";
  }

  std::string out_;
};

}  // namespace

std::string case_to_json(const v1::CaseSpec& spec) {
  std::vector<FieldError> ignored;  // a stored case has passed to_params() already
  v1::CaseSpec full = to_spec(convert_case(spec, {}, ignored));
  // The particle file as written: without the case folder there is nothing to resolve it by.
  if (full.particles().has_file()) {
    full.mutable_particles()->mutable_file()->set_path(spec.particles().file().path());
  }
  return JsonWriter().write(full);
}

}  // namespace hotbed::casefile
