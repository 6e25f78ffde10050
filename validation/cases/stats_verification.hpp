// Verification of the stats estimators for the report, on synthetic truth
// (stats/synthetic_tracks.hpp, exact q-Gaussian samples): the FFT MSD against the direct sum,
// and the coverage of the confidence intervals of the MSD exponent and of the q fit's
// standard error (stats/interval_coverage.hpp: the same experiments as tests/stats).
#pragma once

#include <cstdint>
#include <vector>

#include "validation/check.hpp"

namespace anomdiff::validation {

[[nodiscard]] std::vector<Check> stats_verification(std::uint64_t seed);

}  // namespace anomdiff::validation
