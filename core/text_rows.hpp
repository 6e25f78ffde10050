// Rows of numbers for the text outputs, built in memory and written with one fwrite. A number
// comes out as printf's "%.Ng" writes it (std::to_chars with a precision is specified as printf
// in the C locale: the same characters; tests/core/text_rows_test.cpp checks it against
// snprintf), about four times faster than printf, whose glibc implementation formats through
// multi-precision arithmetic: the silo's trajectory rows were ~3 % of a run's time in printf.
#pragma once

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <string>
#include <string_view>

namespace anomdiff::core {

class TextRows {
 public:
  // The number as "%.{precision}g" formats it.
  TextRows& number(double value, int precision) {
    char* at = room(kMaxNumber);
    used_ = end_of(
        std::to_chars(at, at + kMaxNumber, value, std::chars_format::general, precision).ptr);
    return *this;
  }
  // The integer as "%lld" formats it.
  TextRows& integer(long long value) {
    char* at = room(kMaxNumber);
    used_ = end_of(std::to_chars(at, at + kMaxNumber, value).ptr);
    return *this;
  }
  TextRows& text(std::string_view s) {
    used_ = end_of(std::copy(s.begin(), s.end(), room(s.size())));
    return *this;
  }
  TextRows& text(char c) {
    *room(1) = c;
    ++used_;
    return *this;
  }

  [[nodiscard]] std::string_view view() const noexcept { return {buffer_.data(), used_}; }
  // Writes what was built to f (an error shows in ferror(f), as for fprintf) and starts again.
  void write_to(std::FILE* f) noexcept {
    if (used_ != 0) std::fwrite(buffer_.data(), 1, used_, f);
    used_ = 0;
  }

 private:
  // A double's "%.17g" is at most 24 characters ("-1.2345678901234567e-308"), a long long 20.
  static constexpr std::size_t kMaxNumber = 32;

  // Room for `count` more characters after the used ones; returns where they go.
  char* room(std::size_t count) {
    if (used_ + count > buffer_.size()) buffer_.resize(std::max(2 * buffer_.size(), used_ + count));
    return buffer_.data() + used_;
  }
  [[nodiscard]] std::size_t end_of(const char* at) const noexcept {
    return static_cast<std::size_t>(at - buffer_.data());
  }

  std::string buffer_ = std::string(4096, '\0');
  std::size_t used_ = 0;
};

}  // namespace anomdiff::core
