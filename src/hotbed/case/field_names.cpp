#include "hotbed/case/field_names.h"

#include <algorithm>
#include <cctype>
#include <vector>

namespace hotbed::casefile {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::EnumDescriptor;
using google::protobuf::EnumValueDescriptor;
using google::protobuf::FieldDescriptor;

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t cost = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                                       std::tolower(static_cast<unsigned char>(b[j - 1]))
                                   ? 0
                                   : 1;
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + cost});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

// The prefix all values of `type` share, up to and including the last '_': "DRAG_MODEL_".
std::string common_prefix(const EnumDescriptor& type) {
  if (type.value_count() == 0) return "";
  std::string prefix = type.value(0)->name();
  for (int i = 1; i < type.value_count(); ++i) {
    const std::string& name = type.value(i)->name();
    std::size_t n = 0;
    while (n < prefix.size() && n < name.size() && prefix[n] == name[n]) ++n;
    prefix.resize(n);
  }
  const std::size_t cut = prefix.rfind('_');
  return cut == std::string::npos ? "" : prefix.substr(0, cut + 1);
}

}  // namespace

const FieldDescriptor* find_field(const Descriptor& type, std::string_view name) {
  if (const FieldDescriptor* f = type.FindFieldByName(std::string(name))) return f;
  for (int i = 0; i < type.field_count(); ++i) {
    if (type.field(i)->json_name() == name) return type.field(i);
  }
  return nullptr;
}

std::string suggest_field(const Descriptor& type, std::string_view name) {
  const FieldDescriptor* best = nullptr;
  std::size_t best_distance = std::max<std::size_t>(2, name.size() / 3) + 1;
  for (int i = 0; i < type.field_count(); ++i) {
    const std::string& candidate = type.field(i)->name();
    // A name cut short ("inlet_temp") is as good as a one-letter slip.
    const bool truncated = name.size() >= 4 && candidate.rfind(name, 0) == 0;
    const std::size_t d = truncated ? 1 : edit_distance(name, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = type.field(i);
    }
  }
  return best ? "; did you mean '" + best->name() + "'?" : "";
}

const EnumValueDescriptor* find_enum_value(const EnumDescriptor& type, std::string_view name) {
  return type.FindValueByName(std::string(name));
}

const EnumValueDescriptor* find_enum_value_loosely(const EnumDescriptor& type,
                                                   std::string_view name) {
  const std::string wanted = upper(name);
  if (const EnumValueDescriptor* v = type.FindValueByName(wanted)) return v;
  return type.FindValueByName(common_prefix(type) + wanted);
}

std::string enum_value_names(const EnumDescriptor& type) {
  std::string out;
  for (int i = 0; i < type.value_count(); ++i) {
    if (i > 0) out += ", ";
    out += type.value(i)->name();
  }
  return out;
}

std::string join_path(std::string_view path, std::string_view name) {
  if (path.empty()) return std::string(name);
  return std::string(path) + "." + std::string(name);
}

std::string index_path(std::string_view path, std::size_t index) {
  return std::string(path) + "[" + std::to_string(index) + "]";
}

}  // namespace hotbed::casefile
