#include "core/number_parsing.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace anomdiff::core {

ParsedDouble parse_double(std::string_view token) noexcept {
  ParsedDouble result;
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) {
    result.error = NumberError::kEmpty;
    return result;
  }
  const char* first = token.data();
  const char* last = first + token.size();
  const auto [ptr, ec] = std::from_chars(first, last, result.value);
  if (ec == std::errc::result_out_of_range) {
    result.error = NumberError::kOutOfRange;
  } else if (ec != std::errc() || ptr != last) {
    result.error = NumberError::kNotANumber;
  } else if (!std::isfinite(result.value)) {
    result.error = NumberError::kNotFinite;
  }
  return result;
}

}  // namespace anomdiff::core
