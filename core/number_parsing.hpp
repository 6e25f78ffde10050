// Locale-independent parsing of one number (std::from_chars: the decimal point is always '.',
// whatever LC_NUMERIC says, where strtod follows the locale). The one parser of the numbers
// the project reads from text: trajectory fields (stats/number_parsing.hpp adds its range
// limits and messages) and the command line's lists and profiles.
#pragma once

#include <string_view>

namespace anomdiff::core {

enum class NumberError {
  kNone,        // parsed
  kEmpty,       // nothing (or only a sign) where a number was expected
  kNotANumber,  // not a decimal number, or characters after it
  kOutOfRange,  // beyond the range of a double
  kNotFinite,   // "nan", "inf": from_chars accepts them, no caller does
};

struct ParsedDouble {
  double value = 0.0;
  NumberError error = NumberError::kNone;
};

// The whole token as a finite double: "1", "-2.5e-3", "+4" (a leading '+', which strtod
// accepts and from_chars does not, is allowed). No surrounding whitespace: callers trim.
[[nodiscard]] ParsedDouble parse_double(std::string_view token) noexcept;

}  // namespace anomdiff::core
