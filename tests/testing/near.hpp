// Tolerance helpers for the test suites. Each is itself tested (near_test.cpp) to reject a
// wrong value, so that no assertion built on them can pass vacuously.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace anomdiff::testing {

inline constexpr double kEps = std::numeric_limits<double>::epsilon();  // 2^-52

// |actual - expected| / |expected|; the absolute difference when expected == 0; +infinity
// when either is NaN or they are infinities of different sign.
inline double relative_error(double actual, double expected) {
  if (std::isnan(actual) || std::isnan(expected)) return std::numeric_limits<double>::infinity();
  if (actual == expected) return 0.0;  // includes equal infinities
  if (std::isinf(actual) || std::isinf(expected)) return std::numeric_limits<double>::infinity();
  const double diff = std::abs(actual - expected);
  return expected == 0.0 ? diff : diff / std::abs(expected);
}

// Log relative error (Ceres's examples/nist.cc LRE): the number of agreeing significant
// digits, capped at `cap` (the precision at which the reference is known).
inline double digits_of_agreement(double actual, double expected, double cap = 15.9) {
  const double rel = relative_error(actual, expected);
  if (rel == 0.0) return cap;
  if (std::isinf(rel)) return 0.0;
  return std::clamp(-std::log10(rel), 0.0, cap);
}

}  // namespace anomdiff::testing
