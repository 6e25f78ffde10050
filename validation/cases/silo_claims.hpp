// The seed paper's claims about the silo (validation issue, claims 6-14), each decided from the
// evidence of analyse_orifice (silo_evidence.hpp) by a criterion fixed from the paper's words
// before looking at the outcome (docs/validation.md), with the figures 1-6 written beside them.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "validation/cases/silo_evidence.hpp"
#include "validation/claim.hpp"

namespace anomdiff::validation {

// Each finds the orifices it needs in `evidence` (by value) and is inconclusive, saying so,
// when one is missing.
[[nodiscard]] Claim claim_gaussian_velocity_profile(std::span<const OrificeEvidence> evidence);
[[nodiscard]] Claim claim_ballistic_to_diffusive(std::span<const OrificeEvidence> evidence);
[[nodiscard]] Claim claim_small_orifice_superdiffusive(std::span<const OrificeEvidence> evidence);
[[nodiscard]] Claim claim_early_msd_four_thirds(std::span<const OrificeEvidence> evidence);
[[nodiscard]] Claim claim_stationary_pdfs(std::span<const OrificeEvidence> evidence);
[[nodiscard]] Claim claim_early_pdf_three_halves(std::span<const OrificeEvidence> evidence);
[[nodiscard]] Claim claim_flight_time(std::span<const OrificeEvidence> evidence);
[[nodiscard]] Claim claim_stationary_time_grows(std::span<const OrificeEvidence> evidence);
[[nodiscard]] Claim claim_small_orifice_intermittent(std::span<const OrificeEvidence> evidence);

// Claims 6..14 in order, and figures 1..6 (PNG + the .dat/.gp behind each) written into
// report_dir/figures; each claim lists the figures it rests on (paths relative to report_dir).
// `campaign` (the runs' settings in words, describe(CampaignSettings)) is appended to the
// reason of every inconclusive verdict; empty: nothing appended.
[[nodiscard]] std::vector<Claim> silo_claims(std::span<const OrificeEvidence> evidence,
                                             const std::filesystem::path& report_dir,
                                             const std::string& campaign);

}  // namespace anomdiff::validation
