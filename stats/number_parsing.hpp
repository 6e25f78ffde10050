// The fields of a trajectory file's line: splitting, and numbers parsed by the project's one
// locale-independent parser (core/number_parsing.hpp) within the range the analysis can square
// and sum. Failures are reported as a reason string so that the caller can name the file and
// line.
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

// The largest magnitude a coordinate or a time may have in a trajectory file, and the range
// of --dt (issue 14, item 9). The analysis squares differences of coordinates and sums them
// over samples, and raises times to powers below 3 (t^gamma, gamma = 2/(3 - q) < 3); a double
// holds 1.8e308. At 1e100 those stay finite with room to spare ((2e100)^2 = 4e200 per square,
// summed over up to 1e100 samples; (1e100)^3 = 1e300), so a value beyond it is refused at input,
// naming its line, instead of surfacing as a NaN inside a fit (a 1e308 coordinate gave
// "gamma = -nan"). --dt lies in [1/kMaxInputMagnitude, kMaxInputMagnitude] for the same reason
// (1e-320 is subnormal: 1/dt overflows).
inline constexpr double kMaxInputMagnitude = 1e100;

struct ParsedNumber {
  double value = 0.0;
  const char* error = nullptr;  // null on success, else why the token was refused
};

// A finite double: "1", "-2.5e-3", "+4"; refuses an empty token, trailing characters,
// "nan"/"inf" (which from_chars accepts) with a reason naming non-finite values, and a
// magnitude above kMaxInputMagnitude.
[[nodiscard]] ParsedNumber parse_finite_double(std::string_view token) noexcept;

// An integer id or step; also accepts an integral-valued decimal such as "12.0" (pandas writes
// integer columns with missing values as floats).
[[nodiscard]] std::optional<long> parse_integer(std::string_view token) noexcept;

}  // namespace anomdiff::stats
