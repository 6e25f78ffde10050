// A verification check: a computed value against an exact or independent reference, with the
// tolerance that decides it and the digits of agreement (Ceres examples/nist.cc's LRE).
#pragma once

#include <string>

#include "validation/verdict.hpp"

namespace anomdiff::validation {

struct Check {
  std::string section;     // e.g. "q-Gaussian family"
  std::string name;        // what is checked
  std::string reference;   // where the reference value comes from
  double measured = 0.0;   // e.g. the worst relative error over a grid
  double tolerance = 0.0;  // the bound that decides the verdict, with its basis in `basis`
  std::string basis;       // why the tolerance is what it is
  double digits = 0.0;     // digits of agreement, -log10(relative error), capped
  Verdict verdict = Verdict::kInconclusive;
};

// A check on a worst relative error: holds iff `worst_relative_error` <= `tolerance`;
// digits = -log10(worst_relative_error) capped at `digit_cap` (the reference's precision).
[[nodiscard]] Check relative_error_check(std::string section,
                                         std::string name,
                                         std::string reference,
                                         double worst_relative_error,
                                         double tolerance,
                                         std::string basis,
                                         double digit_cap = 15.9);

// An observed order of convergence against the expected one, within the 0.1 the issues ask:
// holds iff `deviation` = |order - expected_order| (or the worst of several) <= 0.1, NaN and
// infinity failing; digits = -log10(deviation / expected_order), capped at 15.9. `measured` is
// what the report prints (the order itself, or the deviation).
[[nodiscard]] Check order_check(double measured,
                                double deviation,
                                double expected_order,
                                std::string section,
                                std::string name,
                                std::string reference,
                                std::string basis);

}  // namespace anomdiff::validation
