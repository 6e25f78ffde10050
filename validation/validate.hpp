// `anomdiff validate`: runs the verification cases and the paper's claims and assembles the
// report (validation/report.hpp).
#pragma once

#include <string>

#include "validation/report.hpp"

namespace anomdiff::validation {

struct ValidationOptions {
  bool full = false;                   // quick (minutes on two cores) unless set
  unsigned long long seed = 20070524;  // the seed paper's date; fixes every stochastic case
};

// Throws anomdiff::InvalidParameter for invalid options.
void validate(const ValidationOptions& options);

[[nodiscard]] Report run_validation(const ValidationOptions& options);

}  // namespace anomdiff::validation
