// Locale-independent parsing of the fields of a text line (std::from_chars: the decimal point
// is always '.', whatever LC_NUMERIC says). Failures are reported as a reason string so that
// the caller can name the file and line.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace anomdiff::stats {

// Trims spaces and tabs at both ends.
[[nodiscard]] std::string_view trim(std::string_view s) noexcept;

// Splits on `separator`, trimming each field; an empty line gives one empty field.
void split_fields(std::string_view line, char separator, std::vector<std::string_view>& out);
// Splits on runs of spaces and tabs (LAMMPS dumps); no empty fields.
void split_whitespace(std::string_view line, std::vector<std::string_view>& out);

struct ParsedNumber {
  double value = 0.0;
  const char* error = nullptr;  // null on success, else why the token was refused
};

// A finite double: "1", "-2.5e-3", "+4"; refuses an empty token, trailing characters, and
// "nan"/"inf" (which from_chars accepts) with a reason naming non-finite values.
[[nodiscard]] ParsedNumber parse_finite_double(std::string_view token) noexcept;

// An integer id or step; also accepts an integral-valued decimal such as "12.0" (pandas writes
// integer columns with missing values as floats).
[[nodiscard]] std::optional<long> parse_integer(std::string_view token) noexcept;

}  // namespace anomdiff::stats
