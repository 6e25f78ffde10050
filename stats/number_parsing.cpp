#include "stats/number_parsing.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "core/number_parsing.hpp"

namespace anomdiff::stats {

std::string_view trim(std::string_view s) noexcept {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

void split_fields(std::string_view line, char separator, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t at = line.find(separator, start);
    if (at == std::string_view::npos) {
      out.push_back(trim(line.substr(start)));
      return;
    }
    out.push_back(trim(line.substr(start, at - start)));
    start = at + 1;
  }
}

void split_whitespace(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (i < n) {
    while (i < n && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < n && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
}

ParsedNumber parse_finite_double(std::string_view token) noexcept {
  const core::ParsedDouble parsed = core::parse_double(token);
  ParsedNumber result;
  result.value = parsed.value;
  switch (parsed.error) {
    case core::NumberError::kNone:
      if (std::abs(parsed.value) > kMaxInputMagnitude) {
        result.error = "magnitude above 1e100: squares of such values overflow a double";
      }
      break;
    case core::NumberError::kEmpty:
      result.error = "empty field where a number was expected";
      break;
    case core::NumberError::kOutOfRange:
      result.error = "number out of the range of a double";
      break;
    case core::NumberError::kNotANumber:
      result.error = "not a number";
      break;
    case core::NumberError::kNotFinite:
      result.error = "NaN or infinity is not a valid coordinate or time";
      break;
  }
  return result;
}

std::optional<long> parse_integer(std::string_view token) noexcept {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return std::nullopt;
  long value = 0;
  const char* first = token.data();
  const char* last = first + token.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec == std::errc() && ptr == last) return value;
  const ParsedNumber as_double = parse_finite_double(token);
  // 2^53: beyond it a double no longer holds every integer.
  constexpr double kExactIntegerLimit = 9007199254740992.0;
  if (as_double.error == nullptr && std::abs(as_double.value) < kExactIntegerLimit &&
      std::floor(as_double.value) == as_double.value) {
    return static_cast<long>(as_double.value);
  }
  return std::nullopt;
}

}  // namespace anomdiff::stats
