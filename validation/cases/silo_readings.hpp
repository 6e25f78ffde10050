// The silo claims under the documented readings of the mean flow (window_start_msd.hpp): the
// evidence as one reading sees it, and the claims whose verdict depends on the reading.
#pragma once

#include <span>
#include <vector>

#include "validation/cases/silo_evidence.hpp"
#include "validation/claim.hpp"

namespace anomdiff::validation {

// True when one verdict is kHolds and another kFails (an inconclusive one contradicts nothing).
[[nodiscard]] bool decided_verdicts_conflict(std::span<const Verdict> verdicts);

// The verdicts of claims 6-14 (silo_claims.hpp), without figures.
[[nodiscard]] std::vector<Claim> silo_claim_verdicts(std::span<const OrificeEvidence> evidence);

// The evidence as `removal` reads it: the stationary MSD of that reading for claims 7, 8 and 12
// (claim 8 then decides on it alone), and for the two static readings (kStripVelocity,
// kWindowMean) the early MSD with one velocity per strip (claim 9). The PDFs (claims 10, 11)
// keep the default reading.
[[nodiscard]] std::vector<OrificeEvidence> under_reading(std::span<const OrificeEvidence> evidence,
                                                         FlowRemoval removal);

// The evidence with only the default reading of the mean flow: claim 8 decides on it alone.
[[nodiscard]] std::vector<OrificeEvidence> default_reading(
    std::span<const OrificeEvidence> evidence);

// Claims 7, 10 and 12 whose verdicts under the readings of the mean flow conflict (one holds,
// another fails: decided_verdicts_conflict) become kDependsOnReading; every reading's verdict is
// added to the reason (claim 8 decides under every reading itself).
// Claim 9 is decided on the per-lag reading only: its static readings leave the acceleration
// of the flow in the MSD (tests/validation/window_start_msd_test.cpp), so they are reported in
// its result but cannot flip it.
void mark_reading_dependence(std::vector<Claim>& claims, std::span<const OrificeEvidence> evidence);

}  // namespace anomdiff::validation
