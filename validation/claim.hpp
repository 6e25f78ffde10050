// A claim of the seed paper and the verdict our own computation earns for it.
#pragma once

#include <string>
#include <vector>

#include "validation/verdict.hpp"

namespace anomdiff::validation {

struct Claim {
  int id = 0;          // the numbering of the validation issue (1..14)
  std::string claim;   // the paper's statement, quoted or paraphrased with its place
  std::string result;  // our figures, with uncertainties
  Verdict verdict = Verdict::kInconclusive;
  std::string reason;                // why this verdict; for "inconclusive", what would decide it
  std::vector<std::string> figures;  // files in the report directory
};

}  // namespace anomdiff::validation
