#include "core/portable_random.hpp"

#include <cassert>
#include <cmath>
#include <numbers>

namespace anomdiff::core {

double uniform_open01(std::mt19937_64& rng) noexcept {
  constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;  // 2^-53
  const auto k = static_cast<double>(rng() >> 11);
  return (k + 0.5) * kTwoToMinus53;
}

double standard_normal(std::mt19937_64& rng) noexcept {
  const double u1 = uniform_open01(rng);
  const double u2 = uniform_open01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double gamma_variate(double shape, std::mt19937_64& rng) noexcept {
  assert(shape > 0.0);
  if (shape < 1.0) {
    const double boosted = gamma_variate(shape + 1.0, rng);
    return boosted * std::pow(uniform_open01(rng), 1.0 / shape);
  }
  const double d = shape - 1.0 / 3.0;
  const double c = 1.0 / std::sqrt(9.0 * d);
  for (;;) {
    double x;
    double v;
    do {
      x = standard_normal(rng);
      v = 1.0 + c * x;
    } while (v <= 0.0);
    v = v * v * v;
    const double u = uniform_open01(rng);
    const double x2 = x * x;
    if (u < 1.0 - 0.0331 * x2 * x2) return d * v;  // the cheap squeeze
    if (std::log(u) < 0.5 * x2 + d * (1.0 - v + std::log(v))) return d * v;
  }
}

}  // namespace anomdiff::core
