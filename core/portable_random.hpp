// Random variates from a std::mt19937_64 through transformations of our own.
//
// std::normal_distribution and friends are implementation-defined: the same seed gives other
// numbers with libstdc++, libc++ or MSVC. std::mt19937_64's output sequence, by contrast, is
// fixed by the standard, so every variate here is a documented function of that sequence and
// a seed reproduces a run with any conforming compiler (up to the last-ulp differences of the
// platform's libm in log, sqrt, cos).
#pragma once

#include <random>

namespace anomdiff::core {

// Uniform on the open interval (0, 1): (k + 1/2) 2^-53 with k the top 53 bits of one draw.
[[nodiscard]] double uniform_open01(std::mt19937_64& rng) noexcept;

// Standard normal by the Box-Muller transform of two uniform draws (the sine partner is
// discarded so that each call consumes exactly two draws and has no hidden state).
[[nodiscard]] double standard_normal(std::mt19937_64& rng) noexcept;

// Gamma(shape, 1) by Marsaglia & Tsang (ACM TOMS 26, 363, 2000); for shape < 1 the boost
// Gamma(shape) = Gamma(shape + 1) U^(1/shape) of the same paper. Requires shape > 0.
[[nodiscard]] double gamma_variate(double shape, std::mt19937_64& rng) noexcept;

}  // namespace anomdiff::core
