// The arithmetic the contact law and the pair geometry are written in, for one value (double).
// The vector pair pass (dem/pair_pass.cpp) defines the same functions for its lane type, each
// doing in each lane exactly the IEEE operation of its double twin here, so a formula written
// once as a template over the lane type gives bit for bit the same values in both
// (dem/pair_kernel.hpp).
//
//   clamp_below_zero(a)  std::max(a, 0.0)      = (a < 0) ? 0 : a
//   smaller(a, b)        std::min(a, b)        = (b < a) ? b : a
//   copysign_of_minus(m, v) std::copysign(m, -v)  (m's bits without sign, the sign of -v)
//   contact_mask(a, b)   a < b ? 1.0 : 0.0
#pragma once

#include <algorithm>
#include <cmath>

namespace anomdiff::dem {

[[nodiscard]] inline double clamp_below_zero(double a) noexcept { return std::max(a, 0.0); }
[[nodiscard]] inline double smaller(double a, double b) noexcept { return std::min(a, b); }
[[nodiscard]] inline double magnitude(double a) noexcept { return std::fabs(a); }
[[nodiscard]] inline double square_root(double a) noexcept { return std::sqrt(a); }
[[nodiscard]] inline double copysign_of_minus(double m, double v) noexcept {
  return std::copysign(m, -v);
}
[[nodiscard]] inline double contact_mask(double a, double b) noexcept { return a < b ? 1.0 : 0.0; }

}  // namespace anomdiff::dem
