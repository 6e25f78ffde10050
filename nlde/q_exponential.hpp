// Tsallis q-exponential and q-logarithm.
//
//   e_q(x)  = [1 + (1 - q) x]_+^(1/(1-q)),   e_1(x) = exp(x)
//   ln_q(x) = (x^(1-q) - 1) / (1 - q),       ln_1(x) = log(x)
//
// Both are evaluated as exp(log1p((1-q) x) / (1-q)) and expm1((1-q) log x) / (1-q), which
// keeps full relative accuracy as q -> 1: there is no cancellation in either form, so the
// functions are continuous across q = 1 to rounding.
#pragma once

namespace anomdiff::nlde {

// e_q(x). Where 1 + (1 - q) x <= 0 the result is 0 for q < 1 (outside the compact support)
// and +infinity for q > 1 (the pole at x = 1/(q - 1)). Throws InvalidParameter for a NaN q or x.
[[nodiscard]] double q_exp(double q, double x);

// ln_q(x) for x > 0, the inverse of q_exp on its range; ln_q(0) = -1/(1-q) for q < 1 and
// -infinity otherwise. Throws InvalidParameter for x < 0 or NaN arguments.
[[nodiscard]] double q_log(double q, double x);

}  // namespace anomdiff::nlde
