#pragma once
// Reading a case (DESIGN.md §2, `case::load()`): JSON or protobuf text format into a CaseSpec.
// Unknown fields are rejected; every unknown field and mistyped value is reported at once,
// each named by its full path, e.g. `particles.species[1].cuont: unknown field; did you mean
// 'count'? (line 12, column 9)`.

#include <filesystem>
#include <string_view>

#include "hotbed/core/error.h"
#include "hotbed/v1/case.pb.h"

namespace hotbed::casefile {

enum class CaseFormat {
  kJson,  ///< proto JSON; keys may be the proto field names or their lowerCamel JSON names
  kText,  ///< protobuf text format
};

/// The format a case file's extension names: `.json` → kJson; `.textproto`, `.txtpb`,
/// `.pbtxt` → kText. Any other extension is an Error.
Result<CaseFormat> case_format(const std::filesystem::path& file);

/// Parses a case held in memory. `origin` names the text in messages (a file name,
/// "request", …).
Result<v1::CaseSpec> parse_case(std::string_view text, CaseFormat format,
                                std::string_view origin = "case");

/// Reads and parses a case file, its format taken from its extension.
Result<v1::CaseSpec> load_case(const std::filesystem::path& file);

}  // namespace hotbed::casefile
