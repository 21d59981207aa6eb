#pragma once
// Small text helpers shared by the particle file readers (lammps_data.cpp, particle_csv.cpp):
// splitting lines into fields, strict number parsing and "file:line: message" errors.

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hotbed/core/error.h"

namespace hotbed::particles::text {

/// `s` without leading and trailing white space.
std::string_view trim(std::string_view s);

/// The white-space separated tokens of `s`.
std::vector<std::string_view> split_whitespace(std::string_view s);

/// The comma-separated fields of `s`, each trimmed; an empty line gives one empty field.
std::vector<std::string_view> split_commas(std::string_view s);

/// `s` in ASCII lower case.
std::string lowercase(std::string_view s);

/// `s` without one pair of surrounding double quotes.
std::string_view strip_quotes(std::string_view s);

/// A finite number filling the whole token (a leading '+' allowed), else nothing.
std::optional<double> parse_double(std::string_view token);

/// An integer filling the whole token (a leading '+' allowed), else nothing.
std::optional<std::int64_t> parse_integer(std::string_view token);

/// `s` in single quotes, for quoting a bad value in an error message.
std::string in_quotes(std::string_view s);

/// An Error "source:line: message".
Error line_error(const std::string& source, std::size_t line, const std::string& message);

/// Every line of `in` without its line end (a trailing '\r' is dropped).
std::vector<std::string> read_lines(std::istream& in);

/// Whether `line` holds data: neither blank nor a comment (first non-blank character '#').
bool is_content_line(std::string_view line);

}  // namespace hotbed::particles::text
