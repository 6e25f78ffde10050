#include "nlde/q_exponential.hpp"

#include <cmath>
#include <limits>

#include "core/errors.hpp"

namespace anomdiff::nlde {

double q_exp(double q, double x) {
  require_finite("q_exp", "q", q);
  if (std::isnan(x)) throw InvalidParameter("q_exp", "x", x, "must not be NaN");
  if (q == 1.0) return std::exp(x);
  const double one_minus_q = 1.0 - q;
  const double base_minus_one = one_minus_q * x;
  if (base_minus_one <= -1.0) {
    return q < 1.0 ? 0.0 : std::numeric_limits<double>::infinity();
  }
  return std::exp(std::log1p(base_minus_one) / one_minus_q);
}

double q_log(double q, double x) {
  require_finite("q_log", "q", q);
  if (std::isnan(x) || x < 0.0) throw InvalidParameter("q_log", "x", x, "must be >= 0");
  if (q == 1.0) return std::log(x);
  const double one_minus_q = 1.0 - q;
  if (x == 0.0) return q < 1.0 ? -1.0 / one_minus_q : -std::numeric_limits<double>::infinity();
  return std::expm1(one_minus_q * std::log(x)) / one_minus_q;
}

}  // namespace anomdiff::nlde
