#include "hotbed/case/case_loader.h"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>
#include <google/protobuf/util/json_util.h>

#include <algorithm>
#include <cctype>
#include <string>

#include "hotbed/case/json_reader.h"
#include "hotbed/case/json_schema_check.h"
#include "hotbed/case/text_schema_check.h"
#include "hotbed/core/file_text.h"

namespace hotbed::casefile {
namespace {

std::string problems(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " problem" : " problems");
}

// Keeps the first syntax error of the protobuf text parser, with its position.
class FirstError : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    if (!text.empty()) return;
    text = "line " + std::to_string(line + 1) + ", column " + std::to_string(column + 1) + ": " +
           message;
  }
  std::string text;
};

Result<v1::CaseSpec> parse_json_case(std::string_view text, const std::string& origin) {
  Result<JsonValue> tree = parse_json(text);
  if (!tree) return Error{origin + ": not valid JSON: " + tree.error().message};
  if (tree->kind != JsonValue::Kind::kObject) {
    return Error{origin + ": a case must be a JSON object, got " + json_kind_name(tree->kind)};
  }
  std::vector<FieldError> errors;
  check_json_message(*tree, *v1::CaseSpec::descriptor(), "", true, errors);
  if (!errors.empty()) return Error{origin + ": " + problems(errors.size()), std::move(errors)};
  v1::CaseSpec spec;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;
  const auto status = google::protobuf::util::JsonStringToMessage(
      google::protobuf::StringPiece(text.data(), text.size()), &spec, options);
  if (!status.ok()) return Error{origin + ": " + std::string(status.message())};
  return spec;
}

Result<v1::CaseSpec> parse_text_case(std::string_view text, const std::string& origin) {
  std::vector<FieldError> errors;
  check_text_message(text, *v1::CaseSpec::descriptor(), errors);
  if (!errors.empty()) return Error{origin + ": " + problems(errors.size()), std::move(errors)};
  v1::CaseSpec spec;
  FirstError first;
  google::protobuf::TextFormat::Parser parser;
  parser.RecordErrorsTo(&first);
  if (!parser.ParseFromString(std::string(text), &spec)) {
    return Error{origin + ": not valid text format: " + first.text};
  }
  return spec;
}

}  // namespace

Result<CaseFormat> case_format(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".json") return CaseFormat::kJson;
  if (ext == ".textproto" || ext == ".txtpb" || ext == ".pbtxt") return CaseFormat::kText;
  return Error{file.string() + ": unknown case file extension '" + ext +
               "'; use .json, .textproto, .txtpb or .pbtxt"};
}

Result<v1::CaseSpec> parse_case(std::string_view text, CaseFormat format, std::string_view origin) {
  try {
    return format == CaseFormat::kJson ? parse_json_case(text, std::string(origin))
                                       : parse_text_case(text, std::string(origin));
  } catch (const std::exception& e) {
    return Error{std::string(origin) + ": " + e.what()};
  }
}

Result<v1::CaseSpec> load_case(const std::filesystem::path& file) {
  Result<CaseFormat> format = case_format(file);
  if (!format) return format.error();
  try {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
      return Error{file.string() + ": no such case file"};
    }
    const auto text = read_file_text(file);
    if (!text) return Error{file.string() + ": cannot read the case file"};
    return parse_case(*text, *format, file.string());
  } catch (const std::exception& e) {
    return Error{file.string() + ": cannot read the case file: " + e.what()};
  }
}

}  // namespace hotbed::casefile
