#include "validation/check.hpp"

#include <algorithm>
#include <cmath>

namespace anomdiff::validation {

Check relative_error_check(std::string section,
                           std::string name,
                           std::string reference,
                           double worst_relative_error,
                           double tolerance,
                           std::string basis,
                           double digit_cap) {
  Check check;
  check.section = std::move(section);
  check.name = std::move(name);
  check.reference = std::move(reference);
  check.measured = worst_relative_error;
  check.tolerance = tolerance;
  check.basis = std::move(basis);
  if (std::isnan(worst_relative_error)) {
    check.digits = 0.0;
    check.verdict = Verdict::kFails;
    return check;
  }
  check.digits = worst_relative_error == 0.0
                     ? digit_cap
                     : std::clamp(-std::log10(worst_relative_error), 0.0, digit_cap);
  check.verdict = worst_relative_error <= tolerance ? Verdict::kHolds : Verdict::kFails;
  return check;
}

Check order_check(double measured,
                  double deviation,
                  double expected_order,
                  std::string section,
                  std::string name,
                  std::string reference,
                  std::string basis) {
  Check c;
  c.section = std::move(section);
  c.name = std::move(name);
  c.reference = std::move(reference);
  c.measured = measured;
  c.tolerance = 0.1;
  c.basis = std::move(basis);
  const bool finite = std::isfinite(deviation);
  c.digits = finite
                 ? std::clamp(-std::log10(std::max(deviation, 1e-16) / expected_order), 0.0, 15.9)
                 : 0.0;
  c.verdict = finite && deviation <= c.tolerance ? Verdict::kHolds : Verdict::kFails;
  return c;
}

}  // namespace anomdiff::validation
