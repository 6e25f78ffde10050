#include "validation/verdict.hpp"

namespace anomdiff::validation {

std::string_view to_string(Verdict verdict) noexcept {
  switch (verdict) {
    case Verdict::kHolds:
      return "holds";
    case Verdict::kFails:
      return "fails";
    case Verdict::kInconclusive:
      return "inconclusive";
    case Verdict::kDependsOnReading:
      return "depends on the reading";
  }
  return "inconclusive";
}

}  // namespace anomdiff::validation
