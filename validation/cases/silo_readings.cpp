#include "validation/cases/silo_readings.hpp"

#include <string>

#include "validation/cases/silo_claims.hpp"

namespace anomdiff::validation {

bool decided_verdicts_conflict(std::span<const Verdict> verdicts) {
  bool holds = false, fails = false;
  for (Verdict v : verdicts) {
    holds = holds || v == Verdict::kHolds;
    fails = fails || v == Verdict::kFails;
  }
  return holds && fails;
}

std::vector<OrificeEvidence> default_reading(std::span<const OrificeEvidence> evidence) {
  std::vector<OrificeEvidence> out(evidence.begin(), evidence.end());
  for (OrificeEvidence& e : out) e.readings = {e.stationary};
  return out;
}

std::vector<Claim> silo_claim_verdicts(std::span<const OrificeEvidence> evidence) {
  return {claim_gaussian_velocity_profile(evidence),
          claim_ballistic_to_diffusive(evidence),
          claim_small_orifice_superdiffusive(evidence),
          claim_early_msd_four_thirds(evidence),
          claim_stationary_pdfs(evidence),
          claim_early_pdf_three_halves(evidence),
          claim_flight_time(evidence),
          claim_stationary_time_grows(evidence),
          claim_small_orifice_intermittent(evidence)};
}

std::vector<OrificeEvidence> under_reading(std::span<const OrificeEvidence> evidence,
                                           FlowRemoval removal) {
  std::vector<OrificeEvidence> out(evidence.begin(), evidence.end());
  for (OrificeEvidence& e : out) {
    for (const StationaryMsd& r : e.readings) {
      if (r.removal != removal) continue;
      e.stationary = r;
      e.readings = {r};
      break;
    }
    if (removal != FlowRemoval::kPerLagStrip) {
      for (int a = 0; a < 2; ++a) {
        e.early.gamma[a] = e.early.gamma_static[a];
        e.early.fit[a] = e.early.fit_static[a];
      }
      e.early.msd_ratio_z_over_x = e.early.msd_ratio_static;
    }
  }
  return out;
}

void mark_reading_dependence(std::vector<Claim>& claims,
                             std::span<const OrificeEvidence> evidence) {
  std::vector<std::vector<Claim>> alternatives;
  std::vector<FlowRemoval> names;
  for (FlowRemoval removal : kFlowRemovals) {
    if (removal == FlowRemoval::kStripVelocity) continue;  // the default
    alternatives.push_back(silo_claim_verdicts(under_reading(evidence, removal)));
    names.push_back(removal);
  }
  for (Claim& c : claims) {
    if (c.id != 7 && c.id != 8 && c.id != 10 && c.id != 12) continue;
    std::string list = std::string(flow_removal_name(FlowRemoval::kStripVelocity)) +
                       " (default): " + std::string(to_string(c.verdict));
    std::vector<Verdict> verdicts = {c.verdict};
    for (std::size_t k = 0; k < alternatives.size(); ++k) {
      for (const Claim& alt : alternatives[k]) {
        if (alt.id != c.id) continue;
        list += "; " + std::string(flow_removal_name(names[k])) + ": " +
                std::string(to_string(alt.verdict));
        verdicts.push_back(alt.verdict);
      }
    }
    if (c.id != 8 && decided_verdicts_conflict(verdicts)) {
      c.verdict = Verdict::kDependsOnReading;
      c.reason = "the readings of the mean flow disagree (" + list + "). " + c.reason;
    } else if (c.id != 8) {
      c.reason += " Readings of the mean flow: " + list + ".";
    }
  }
}

}  // namespace anomdiff::validation
