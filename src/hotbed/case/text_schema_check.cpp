#include "hotbed/case/text_schema_check.h"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>

#include <cctype>
#include <cstdint>
#include <limits>
#include <map>
#include <string>

#include "hotbed/case/field_names.h"

namespace hotbed::casefile {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::FieldDescriptor;
using google::protobuf::io::Tokenizer;

// Syntax errors are left to the protobuf parser, which words them well; only note that one
// happened.
class SyntaxErrorFlag : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int, google::protobuf::io::ColumnNumber, const std::string&) override {
    failed = true;
  }
  bool failed = false;
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

class TextWalker {
 public:
  TextWalker(std::string_view text, std::vector<FieldError>& errors)
      : input_(text.data(), static_cast<int>(text.size())),
        tokenizer_(&input_, &syntax_),
        errors_(errors) {
    // The settings of TextFormat::Parser, so that both read the same tokens.
    tokenizer_.set_allow_f_after_float(true);
    tokenizer_.set_comment_style(Tokenizer::SH_COMMENT_STYLE);
    tokenizer_.set_require_space_after_number(false);
    tokenizer_.set_allow_multiline_strings(true);
    tokenizer_.Next();
  }

  bool run(const Descriptor& type) { return walk(type, "", nullptr) && !syntax_.failed; }

 private:
  const Tokenizer::Token& token() const { return tokenizer_.current(); }
  void next() { tokenizer_.Next(); }
  bool at_end() const { return token().type == Tokenizer::TYPE_END; }
  bool at_symbol(const char* s) const {
    return token().type == Tokenizer::TYPE_SYMBOL && token().text == s;
  }
  bool consume(const char* s) {
    if (!at_symbol(s)) return false;
    next();
    return true;
  }

  static std::string position(int line, int column) {
    return " (line " + std::to_string(line + 1) + ", column " + std::to_string(column + 1) + ")";
  }

  void fail(const std::string& path, const std::string& message, int line, int column) {
    errors_.push_back(FieldError{path, message + position(line, column)});
  }

  // Reads the fields of one message up to `close` ("}" or ">"), or to the end at the top.
  bool walk(const Descriptor& type, const std::string& path, const char* close) {
    std::map<const FieldDescriptor*, std::size_t> counts;
    while (true) {
      if (close ? consume(close) : at_end()) return true;
      if (at_end()) return false;
      const int line = token().line;
      const int column = token().column;
      if (at_symbol("[")) {
        fail(join_path(path, "[...]"), "extensions and Any are not part of a case", line, column);
        if (!skip_block("[")) return false;
        consume(":");
        if (!skip_value()) return false;
        consume(";") || consume(",");
        continue;
      }
      if (token().type != Tokenizer::TYPE_IDENTIFIER) return false;
      const std::string name = token().text;
      next();
      const bool colon = consume(":");
      const FieldDescriptor* field = type.FindFieldByName(name);
      if (!field) {
        fail(join_path(path, name), "unknown field" + suggest_field(type, name), line, column);
        if (!skip_value()) return false;
      } else if (!field_value(*field, join_path(path, field->name()), colon, counts[field])) {
        return false;
      }
      consume(";") || consume(",");
    }
  }

  bool field_value(const FieldDescriptor& field, const std::string& path, bool colon,
                   std::size_t& count) {
    const bool is_message = field.cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE;
    if (!is_message && !colon) return false;
    const auto element_path = [&] {
      return field.is_repeated() ? index_path(path, count++) : path;
    };
    if (!at_symbol("[")) {
      const std::string p = element_path();
      return is_message ? message_value(field, p) : scalar_value(field, p);
    }
    if (!field.is_repeated()) fail(path, "is not a list", token().line, token().column);
    next();
    if (consume("]")) return true;
    while (true) {
      const std::string p = element_path();
      if (!(is_message ? message_value(field, p) : scalar_value(field, p))) return false;
      if (consume(",")) continue;
      return consume("]");
    }
  }

  bool message_value(const FieldDescriptor& field, const std::string& path) {
    const char* close = at_symbol("{") ? "}" : at_symbol("<") ? ">" : nullptr;
    if (!close) {
      fail(path, "expected a message in { }, got " + token().text, token().line, token().column);
      return skip_scalar();
    }
    next();
    return walk(*field.message_type(), path, close);
  }

  bool scalar_value(const FieldDescriptor& field, const std::string& path) {
    const int line = token().line;
    const int column = token().column;
    if (at_symbol("{") || at_symbol("<")) {
      fail(path, "expected a value, got a message", line, column);
      return skip_value();
    }
    const bool negative = consume("-");
    const Tokenizer::Token value = token();
    const std::string shown = (negative ? "-" : "") + value.text;
    if (value.type == Tokenizer::TYPE_STRING) {
      while (token().type == Tokenizer::TYPE_STRING) next();  // adjacent strings concatenate
    } else if (value.type == Tokenizer::TYPE_IDENTIFIER || value.type == Tokenizer::TYPE_INTEGER ||
               value.type == Tokenizer::TYPE_FLOAT) {
      next();
    } else {
      return false;
    }
    const std::string problem = scalar_problem(field, value, negative, shown);
    if (!problem.empty()) fail(path, problem, line, column);
    return true;
  }

  static std::string scalar_problem(const FieldDescriptor& field, const Tokenizer::Token& value,
                                    bool negative, const std::string& shown) {
    const auto type = value.type;
    switch (field.cpp_type()) {
      case FieldDescriptor::CPPTYPE_STRING:
        return type == Tokenizer::TYPE_STRING && !negative ? "" : "expected a string, got " + shown;
      case FieldDescriptor::CPPTYPE_BOOL: {
        static const char* const kWords[] = {"true", "True", "t", "false", "False", "f"};
        bool ok = !negative && type == Tokenizer::TYPE_INTEGER &&
                  (value.text == "0" || value.text == "1");
        for (const char* w : kWords) ok = ok || (!negative && value.text == w);
        return ok ? "" : "expected true or false, got " + shown;
      }
      case FieldDescriptor::CPPTYPE_DOUBLE:
      case FieldDescriptor::CPPTYPE_FLOAT: {
        const std::string word = lower(value.text);
        const bool ok = type == Tokenizer::TYPE_INTEGER || type == Tokenizer::TYPE_FLOAT ||
                        (type == Tokenizer::TYPE_IDENTIFIER &&
                         (word == "inf" || word == "infinity" || word == "nan"));
        return ok ? "" : "expected a number, got " + shown;
      }
      case FieldDescriptor::CPPTYPE_ENUM: {
        const auto& e = *field.enum_type();
        if (type == Tokenizer::TYPE_IDENTIFIER && !negative) {
          return find_enum_value(e, value.text)
                     ? ""
                     : "unknown value " + value.text + "; expected one of " + enum_value_names(e);
        }
        std::uint64_t n = 0;
        const bool ok = type == Tokenizer::TYPE_INTEGER &&
                        Tokenizer::ParseInteger(value.text, 2147483648ull, &n) &&
                        (negative || n <= 2147483647ull);
        return ok ? "" : "expected one of " + enum_value_names(e) + ", got " + shown;
      }
      default:
        return integer_problem(field, value, negative, shown);
    }
  }

  static std::string integer_problem(const FieldDescriptor& field, const Tokenizer::Token& value,
                                     bool negative, const std::string& shown) {
    if (value.type != Tokenizer::TYPE_INTEGER) return "expected an integer, got " + shown;
    std::uint64_t max_positive = 0;
    std::uint64_t max_negative = 0;
    std::string range;
    switch (field.cpp_type()) {
      case FieldDescriptor::CPPTYPE_INT32:
        max_positive = std::numeric_limits<std::int32_t>::max();
        max_negative = max_positive + 1;
        range = "[-2147483648, 2147483647]";
        break;
      case FieldDescriptor::CPPTYPE_INT64:
        max_positive = std::numeric_limits<std::int64_t>::max();
        max_negative = max_positive + 1;
        range = "[-9223372036854775808, 9223372036854775807]";
        break;
      case FieldDescriptor::CPPTYPE_UINT32:
        max_positive = std::numeric_limits<std::uint32_t>::max();
        range = "[0, 4294967295]";
        break;
      default:
        max_positive = std::numeric_limits<std::uint64_t>::max();
        range = "[0, 18446744073709551615]";
        break;
    }
    std::uint64_t n = 0;
    const bool parsed =
        Tokenizer::ParseInteger(value.text, std::numeric_limits<std::uint64_t>::max(), &n);
    const bool fits = parsed && (negative ? n <= max_negative : n <= max_positive);
    return fits ? "" : "must be an integer in " + range + ", got " + shown;
  }

  // Skips a value whose field is unknown: a message, a list or a scalar.
  bool skip_value() {
    if (at_symbol("{")) return skip_block("{");
    if (at_symbol("<")) return skip_block("<");
    if (at_symbol("[")) return skip_block("[");
    return skip_scalar();
  }

  bool skip_scalar() {
    consume("-");
    if (token().type == Tokenizer::TYPE_STRING) {
      while (token().type == Tokenizer::TYPE_STRING) next();
      return true;
    }
    if (token().type == Tokenizer::TYPE_IDENTIFIER || token().type == Tokenizer::TYPE_INTEGER ||
        token().type == Tokenizer::TYPE_FLOAT) {
      next();
      return true;
    }
    return false;
  }

  // Skips from `open` to its matching close, counting every kind of bracket.
  bool skip_block(const char* open) {
    if (!consume(open)) return false;
    int depth = 1;
    while (depth > 0) {
      if (at_end()) return false;
      if (at_symbol("{") || at_symbol("<") || at_symbol("[")) ++depth;
      if (at_symbol("}") || at_symbol(">") || at_symbol("]")) --depth;
      next();
    }
    return true;
  }

  google::protobuf::io::ArrayInputStream input_;
  SyntaxErrorFlag syntax_;
  mutable Tokenizer tokenizer_;  // current() is not const in protobuf 3.21
  std::vector<FieldError>& errors_;
};

}  // namespace

bool check_text_message(std::string_view text, const Descriptor& type,
                        std::vector<FieldError>& errors) {
  return TextWalker(text, errors).run(type);
}

}  // namespace hotbed::casefile
