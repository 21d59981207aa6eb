#pragma once
// Finding case fields and enum values by name, with a suggestion for a misspelt one.

#include <google/protobuf/descriptor.h>

#include <string>
#include <string_view>

namespace hotbed::casefile {

/// The field of `type` named `name` (its proto name or its lowerCamel JSON name), or null.
const google::protobuf::FieldDescriptor* find_field(const google::protobuf::Descriptor& type,
                                                    std::string_view name);

/// "; did you mean 'count'?" when a field of `type` is close to `name`; else "".
std::string suggest_field(const google::protobuf::Descriptor& type, std::string_view name);

/// The value named `name` exactly, or null.
const google::protobuf::EnumValueDescriptor* find_enum_value(
    const google::protobuf::EnumDescriptor& type, std::string_view name);

/// Like find_enum_value, but also takes the name without the enum's prefix and in any case:
/// "huilin_gidaspow" finds DRAG_MODEL_HUILIN_GIDASPOW. For command-line overrides.
const google::protobuf::EnumValueDescriptor* find_enum_value_loosely(
    const google::protobuf::EnumDescriptor& type, std::string_view name);

/// "A, B, C": the names of the enum's values.
std::string enum_value_names(const google::protobuf::EnumDescriptor& type);

/// `path.name`, or `name` at the top.
std::string join_path(std::string_view path, std::string_view name);

/// `path[index]`.
std::string index_path(std::string_view path, std::size_t index);

}  // namespace hotbed::casefile
