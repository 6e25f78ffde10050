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

}  // namespace anomdiff::validation
