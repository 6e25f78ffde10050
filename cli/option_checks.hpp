// CLI11 validators for option values that CLI11's own do not cover: CLI::PositiveNumber and
// CLI::Range let NaN through (every comparison with NaN is false). A value they refuse is a
// usage error (exit 2) naming the option: "anomdiff: usage error: --lag: ...". And the one
// warning about a thread count.
#pragma once

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "core/thread_count.hpp"

namespace anomdiff::cli {

namespace detail {
inline bool parse_double(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}
}  // namespace detail

// A finite number (not nan, inf or 1e400).
inline CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        if (!detail::parse_double(text, v) || !std::isfinite(v)) {
          return "'" + text + "' is not a finite number";
        }
        return {};
      },
      "FINITE");
}

// A finite number in [lo, hi].
inline CLI::Validator finite_in(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        double v = 0;
        if (!detail::parse_double(text, v) || !std::isfinite(v) || v < lo || v > hi) {
          return "'" + text + "' is not a finite number in [" + CLI::detail::to_string(lo) + ", " +
                 CLI::detail::to_string(hi) + "]";
        }
        return {};
      },
      "FINITE in [" + CLI::detail::to_string(lo) + ", " + CLI::detail::to_string(hi) + "]");
}

// A finite number > 0.
inline CLI::Validator finite_positive() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        if (!detail::parse_double(text, v) || !std::isfinite(v) || !(v > 0.0)) {
          return "'" + text + "' is not a finite number > 0";
        }
        return {};
      },
      "FINITE > 0");
}

// An integer in [lo, hi] (written as an integer: "2.5" and "1e3" are refused).
inline CLI::Validator integer_in(long lo, long hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long v = text.empty() ? 0 : std::strtol(text.c_str(), &end, 10);
        if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || v < lo ||
            v > hi) {
          return "'" + text + "' is not an integer " +
                 (hi == std::numeric_limits<long>::max()
                      ? ">= " + std::to_string(lo)
                      : "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
        }
        return {};
      },
      "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

// Threads: more than this is a typing error, not a machine (OpenMP would start them all).
inline constexpr long kMaxThreads = 1024;

// A warning on stderr when `threads` (what `option` asked for, after validation) exceed the CPUs
// this process may run on: dem's threads then share CPUs and run slower than fewer would
// (docs/dem.md "The step's own threads"); the results are the same.
inline void warn_above_cpus(const char* command, const std::string& option, int threads) {
  const int cpus = core::usable_cpus();
  if (threads <= cpus) return;
  std::fprintf(stderr,
               "%s: warning: %s: %d threads on %d CPU%s run slower than %d would (the results "
               "are the same)\n",
               command, option.c_str(), threads, cpus, cpus == 1 ? "" : "s", cpus);
}

}  // namespace anomdiff::cli
