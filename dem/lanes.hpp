// The arithmetic the contact law and the pair geometry are written in, for one value (double)
// or, with SSE2 (baseline on x86-64), two at once (Lanes2). Each Lanes2 operation does in each
// lane exactly the IEEE operation of its double twin, so a formula written once as a template
// over the lane type gives bit for bit the same values in both (dem/pair_kernel.hpp).
//
//   clamp_below_zero(a)  std::max(a, 0.0)      = (a < 0) ? 0 : a      = maxpd(0, a)
//   smaller(a, b)        std::min(a, b)        = (b < a) ? b : a      = minpd(b, a)
//   copysign_of_minus(m, v) std::copysign(m, -v)  (m's bits without sign, the sign of -v)
//   contact_mask(a, b)   a < b ? 1.0 : 0.0
#pragma once

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace anomdiff::dem {

[[nodiscard]] inline double clamp_below_zero(double a) noexcept { return std::max(a, 0.0); }
[[nodiscard]] inline double smaller(double a, double b) noexcept { return std::min(a, b); }
[[nodiscard]] inline double magnitude(double a) noexcept { return std::fabs(a); }
[[nodiscard]] inline double square_root(double a) noexcept { return std::sqrt(a); }
[[nodiscard]] inline double copysign_of_minus(double m, double v) noexcept {
  return std::copysign(m, -v);
}
[[nodiscard]] inline double contact_mask(double a, double b) noexcept { return a < b ? 1.0 : 0.0; }

#if defined(__SSE2__)
// Two doubles, lane 0 and lane 1.
struct Lanes2 {
  __m128d v;
  // Lane 0 = a[l0], lane 1 = a[l1].
  [[nodiscard]] static Lanes2 gather(const double* a, int l0, int l1) noexcept {
    return {_mm_set_pd(a[l1], a[l0])};
  }
};

[[nodiscard]] inline Lanes2 operator+(Lanes2 a, Lanes2 b) noexcept {
  return {_mm_add_pd(a.v, b.v)};
}
[[nodiscard]] inline Lanes2 operator-(Lanes2 a, Lanes2 b) noexcept {
  return {_mm_sub_pd(a.v, b.v)};
}
[[nodiscard]] inline Lanes2 operator*(Lanes2 a, Lanes2 b) noexcept {
  return {_mm_mul_pd(a.v, b.v)};
}
[[nodiscard]] inline Lanes2 operator*(double a, Lanes2 b) noexcept {
  return {_mm_mul_pd(_mm_set1_pd(a), b.v)};
}
[[nodiscard]] inline Lanes2 operator/(double a, Lanes2 b) noexcept {
  return {_mm_div_pd(_mm_set1_pd(a), b.v)};
}
[[nodiscard]] inline Lanes2 operator-(Lanes2 a) noexcept {  // flips the sign bit, as -x does
  return {_mm_xor_pd(a.v, _mm_set1_pd(-0.0))};
}
[[nodiscard]] inline Lanes2 square_root(Lanes2 a) noexcept { return {_mm_sqrt_pd(a.v)}; }
[[nodiscard]] inline Lanes2 magnitude(Lanes2 a) noexcept {
  return {_mm_andnot_pd(_mm_set1_pd(-0.0), a.v)};
}
[[nodiscard]] inline Lanes2 clamp_below_zero(Lanes2 a) noexcept {
  return {_mm_max_pd(_mm_setzero_pd(), a.v)};
}
[[nodiscard]] inline Lanes2 smaller(Lanes2 a, Lanes2 b) noexcept { return {_mm_min_pd(b.v, a.v)}; }
[[nodiscard]] inline Lanes2 copysign_of_minus(Lanes2 m, Lanes2 v) noexcept {
  const __m128d sign = _mm_set1_pd(-0.0);
  return {_mm_or_pd(_mm_andnot_pd(sign, m.v), _mm_andnot_pd(v.v, sign))};
}
[[nodiscard]] inline Lanes2 contact_mask(Lanes2 a, Lanes2 b) noexcept {
  return {_mm_and_pd(_mm_cmplt_pd(a.v, b.v), _mm_set1_pd(1.0))};
}
#endif

}  // namespace anomdiff::dem
