// The outcome of a verification check or of a claim of the seed paper.
#pragma once

#include <string_view>

namespace anomdiff::validation {

// "holds": our computation agrees with the statement within its stated uncertainty;
// "fails": it disagrees beyond it; "inconclusive": the computation that could decide was not
// run at a sufficient scale (the reason is always given beside it); "depends on the reading":
// documented readings of an unclear point (how the mean flow is removed, the floor, the normal
// force law) decide it differently, each figure given beside it.
enum class Verdict { kHolds, kFails, kInconclusive, kDependsOnReading };

[[nodiscard]] std::string_view to_string(Verdict verdict) noexcept;

}  // namespace anomdiff::validation
