#include "validation/cases/silo_claims.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "validation/figures/silo_figures.hpp"

namespace anomdiff::validation {

namespace {

const char* const kAxisName[2] = {"x", "z"};

const OrificeEvidence* find(std::span<const OrificeEvidence> evidence, double orifice) {
  for (const OrificeEvidence& e : evidence) {
    if (std::abs(e.orifice - orifice) < 1e-6) return &e;
  }
  return nullptr;
}

std::string d_name(double orifice) { return format_number(orifice) + " d"; }

Claim missing(Claim claim, double orifice) {
  claim.verdict = Verdict::kInconclusive;
  claim.result = "no runs of the " + d_name(orifice) + " orifice";
  claim.reason = "the campaign did not include the " + d_name(orifice) + " orifice";
  return claim;
}

// A condition on an estimate with a label, for the result text and the verdict.
struct Condition {
  std::string text;
  Band band;
};

const char* band_word(Band b) {
  switch (b) {
    case Band::kInside:
      return "yes";
    case Band::kOutside:
      return "NO";
    case Band::kUndecided:
      return "undecided";
  }
  return "undecided";
}

// Verdict and reason from the conditions; `deciding` says what the full run adds.
void decide(Claim& claim,
            const std::vector<Condition>& conditions,
            const std::string& criterion,
            const std::string& deciding) {
  std::vector<Band> bands;
  std::string list;
  for (const Condition& c : conditions) {
    bands.push_back(c.band);
    list += (list.empty() ? "" : "; ") + c.text + ": " + band_word(c.band);
  }
  claim.verdict = all_of(bands);
  claim.reason = "criterion: " + criterion + ". Conditions: " + list + ".";
  if (claim.verdict == Verdict::kInconclusive) claim.reason += " " + deciding;
}

Estimate difference(const Estimate& a, const Estimate& b) {
  Estimate d;
  d.value = a.value - b.value;
  d.err = std::hypot(a.err, b.err);
  return d;
}

Estimate exact(double v) {
  Estimate e;
  e.value = v;
  e.err = 0.0;
  return e;
}

Estimate scaled(const Estimate& e, double factor) {
  Estimate s = e;
  s.value *= factor;
  s.err *= std::abs(factor);
  return s;
}

std::string notes_of(const OrificeEvidence& e) {
  std::string s;
  for (const std::string& n : e.notes) s += " [" + d_name(e.orifice) + ": " + n + "]";
  return s;
}

const std::string kMoreRuns =
    "Undecided conditions need smaller errors: the full campaign (20 runs of 5000 grains per "
    "orifice, longer discharges) shrinks the run-to-run error about 3x.";

}  // namespace

Claim claim_gaussian_velocity_profile(std::span<const OrificeEvidence> evidence) {
  Claim claim;
  claim.id = 6;
  claim.claim =
      "in the stationary regime the velocity profile is Gaussian (Eq. 6) with diffusion length "
      "B = 2.2 +- 0.2 d for the larger orifices (Sec. 3.1, fig. 1)";
  std::vector<Condition> conditions;
  std::string result;
  for (double orifice : {11.0, 16.0}) {
    const OrificeEvidence* e = find(evidence, orifice);
    if (e == nullptr) return missing(claim, orifice);
    const VelocityProfileFit& p = e->profile;
    if (!p.ok) {
      result += d_name(orifice) + ": no profile fit (" + p.message + "); ";
      conditions.push_back({d_name(orifice) + " profile fitted", Band::kUndecided});
      continue;
    }
    result += d_name(orifice) + ": B = " + format_estimate(e->B) +
              " d (virtual origin y0 = " + format_number(p.y0) + " +- " + format_number(p.y0_err) +
              " d; with z from the outlet plane B = " + format_number(p.B_origin_at_outlet) +
              " +- " + format_number(p.B_origin_at_outlet_err) + " d), " +
              std::to_string(p.rows.size()) +
              " rows, Gaussian chi2/dof = " + format_number(p.chi2) + "/" + std::to_string(p.dof) +
              " (p = " + format_number(p.p_value) + "); ";
    conditions.push_back({d_name(orifice) + " B in [1.8, 2.6]", in_band(e->B, 1.8, 2.6)});
    conditions.push_back({d_name(orifice) + " Gaussian rows (p >= 0.001)",
                          p.p_value >= 1e-3 ? Band::kInside : Band::kOutside});
  }
  claim.result = result;
  decide(claim, conditions,
         "for 11 and 16 d, B's 95% interval (B +- 2 se) inside 2.2 +- 2 x 0.2 d (the paper's "
         "+-0.2 taken as its standard error), and the per-row Gaussian fits not rejected by "
         "chi^2 at p = 0.001",
         kMoreRuns);
  claim.figures = {"figures/fig1_velocity_field.png"};
  return claim;
}

Claim claim_ballistic_to_diffusive(std::span<const OrificeEvidence> evidence) {
  Claim claim;
  claim.id = 7;
  claim.claim =
      "for the 16 d orifice the MSD is ballistic below about one diameter of mean displacement "
      "and diffusive above (Sec. 3.1, fig. 4a)";
  const OrificeEvidence* e = find(evidence, 16.0);
  if (e == nullptr) return missing(claim, 16.0);
  const StationaryMsd& s = e->stationary;
  if (!s.ok) {
    claim.result = "no stationary MSD: " + s.message + notes_of(*e);
    claim.reason = "the stationary regime could not be analysed";
    return claim;
  }
  std::vector<Condition> conditions;
  std::string result =
      "two-regime fit of MSD against the mean displacement (mean flow profile removed, "
      "time-averaged, stride " +
      std::to_string(e->stride) + "): ";
  for (int a = 0; a < 2; ++a) {
    result += std::string(kAxisName[a]) + ": slope below " + format_estimate(s.gamma_short[a]) +
              ", above " + format_estimate(s.gamma_long[a]) + ", crossover at " +
              format_estimate(s.crossover_displacement[a]) + " d; ";
    conditions.push_back({std::string(kAxisName[a]) + " ballistic (slope in [1.7, 2.3])",
                          in_band(s.gamma_short[a], 1.7, 2.3)});
    conditions.push_back({std::string(kAxisName[a]) + " diffusive (slope in [0.7, 1.3])",
                          in_band(s.gamma_long[a], 0.7, 1.3)});
    conditions.push_back({std::string(kAxisName[a]) + " crossover in [0.3, 3] d",
                          in_band(s.crossover_displacement[a], 0.3, 3.0)});
  }
  result += "mean displacement range " +
            format_number(
                s.curve[1].mean_displacement.empty() ? 0.0 : s.curve[1].mean_displacement.front()) +
            "-" +
            format_number(
                s.curve[1].mean_displacement.empty() ? 0.0 : s.curve[1].mean_displacement.back()) +
            " d" + notes_of(*e);
  claim.result = result;
  decide(claim, conditions,
         "for x and z: the 95% intervals of the short-range slope inside 2 +- 0.3, of the "
         "long-range slope inside 1 +- 0.3, and of the crossover inside [0.3, 3] d (one "
         "diameter within half a decade)",
         kMoreRuns + " The diffusive side needs mean displacements well above 1 d (longer runs).");
  claim.figures = {"figures/fig4_msd_vs_displacement.png"};
  return claim;
}

Claim claim_small_orifice_superdiffusive(std::span<const OrificeEvidence> evidence) {
  Claim claim;
  claim.id = 8;
  claim.claim =
      "for the 3.8 d orifice there is no clear crossover, and the motion is superdiffusive at "
      "all scales (Sec. 3.1, fig. 4b)";
  const OrificeEvidence* e = find(evidence, 3.8);
  if (e == nullptr) return missing(claim, 3.8);
  const StationaryMsd& s = e->stationary;
  if (!s.ok) {
    claim.result = "no stationary MSD: " + s.message + notes_of(*e);
    claim.reason = "the stationary regime could not be analysed";
    return claim;
  }
  std::vector<Condition> conditions;
  std::string result;
  for (int a = 0; a < 2; ++a) {
    const Estimate change = difference(s.gamma_short[a], s.gamma_long[a]);
    result += std::string(kAxisName[a]) + ": smallest local slope " +
              format_estimate(s.min_slope[a]) + ", slope change at the fitted break " +
              format_estimate(change) + "; ";
    conditions.push_back(
        {std::string(kAxisName[a]) + " every local slope > 1", above(s.min_slope[a], 1.0)});
    conditions.push_back(
        {std::string(kAxisName[a]) + " slope change within +-0.5", in_band(change, -0.5, 0.5)});
  }
  claim.result = result + notes_of(*e);
  decide(claim, conditions,
         "for x and z: the smallest local slope of the stationary MSD above 1 beyond 2 se "
         "(superdiffusive at every scale), and the two-regime fit's change of slope within "
         "+-0.5 (no crossover: half the ballistic-to-diffusive change of 1)",
         kMoreRuns);
  claim.figures = {"figures/fig4_msd_vs_displacement.png"};
  return claim;
}

Claim claim_early_msd_four_thirds(std::span<const OrificeEvidence> evidence) {
  Claim claim;
  claim.id = 9;
  claim.claim =
      "at the beginning of the discharge <dx^2> ~ <dz^2> ~ t^(4/3) for all orifices (Sec. 4, "
      "fig. 6)";
  std::vector<Condition> conditions;
  std::string result = "aging MSD from the opening, gamma with sandwich/run-scatter errors: ";
  if (evidence.empty()) {
    claim.result = "no runs";
    claim.reason = "no orifice analysed";
    return claim;
  }
  for (const OrificeEvidence& e : evidence) {
    if (!e.early.ok) {
      result += d_name(e.orifice) + ": " + e.early.message + "; ";
      conditions.push_back({d_name(e.orifice) + " early MSD", Band::kUndecided});
      continue;
    }
    result += d_name(e.orifice) + " (t <= " + format_number(e.early.t_end) + " tau): gamma_x " +
              format_estimate(e.early.gamma[0]) + ", gamma_z " + format_estimate(e.early.gamma[1]) +
              ", MSD_z/MSD_x " + format_number(e.early.msd_ratio_z_over_x) + "; ";
    for (int a = 0; a < 2; ++a) {
      conditions.push_back({d_name(e.orifice) + " gamma_" + kAxisName[a] + " in [7/6, 3/2]",
                            in_band(e.early.gamma[a], 7.0 / 6.0, 1.5)});
    }
    conditions.push_back({d_name(e.orifice) + " MSD_z/MSD_x in [1/2, 2]",
                          in_band(exact(e.early.msd_ratio_z_over_x), 0.5, 2.0)});
  }
  claim.result = result;
  for (const OrificeEvidence& e : evidence) claim.result += notes_of(e);
  decide(claim, conditions,
         "for every orifice and axis the 95% interval of gamma inside [7/6, 3/2] (closer to "
         "4/3 than to the diffusive 1 or to 5/3), and the two MSDs within a factor 2 at the end "
         "of the window (\"approximately equal\")",
         kMoreRuns);
  claim.figures = {"figures/fig6_early_msd.png"};
  return claim;
}

Claim claim_stationary_pdfs(std::span<const OrificeEvidence> evidence) {
  Claim claim;
  claim.id = 10;
  claim.claim =
      "in the stationary regime PDFs over short windows are non-Gaussian and fat-tailed; the "
      "horizontal ones become Gaussian for displacements larger than d, the vertical ones stay "
      "fat-tailed (Sec. 3.1, figs. 2, 3)";
  std::vector<Condition> conditions;
  std::string result = "q by maximum likelihood (LR p against the Gaussian): ";
  for (double orifice : {11.0, 16.0}) {
    const OrificeEvidence* e = find(evidence, orifice);
    if (e == nullptr) return missing(claim, orifice);
    for (int which = 0; which < 2; ++which) {
      for (int a = 0; a < 2; ++a) {
        const PdfEvidence& p = which == 0 ? e->short_pdf[a] : e->long_pdf[a];
        const std::string label =
            d_name(orifice) + (which == 0 ? " short " : " long ") + kAxisName[a];
        if (!p.ok) {
          result += label + ": " + p.message + "; ";
          conditions.push_back({label, Band::kUndecided});
          continue;
        }
        result += label + " (" + format_number(p.mean_displacement) + " d, " +
                  std::to_string(p.count) + " values): q = " + format_estimate(p.q) + " (LR p " +
                  format_number(p.fit.lr_p_value) + "); ";
        if (which == 1 && a == 0) {
          conditions.push_back({label + " Gaussian (q in [0.9, 1.1])", in_band(p.q, 0.9, 1.1)});
        } else {
          conditions.push_back({label + " fat-tailed (q > 1.1)", above(p.q, 1.1)});
        }
      }
    }
  }
  claim.result = result;
  decide(claim, conditions,
         "for 11 and 16 d: short windows (mean displacement 0.1 d) q > 1.1 beyond 2 se in x and "
         "z; long windows (2 d): q_x's interval inside [0.9, 1.1] (Gaussian: kurtosis excess "
         "below ~0.35) and q_z > 1.1 beyond 2 se",
         kMoreRuns);
  claim.figures = {"figures/fig2_pdf_short.png", "figures/fig3_pdf_long.png"};
  return claim;
}

Claim claim_early_pdf_three_halves(std::span<const OrificeEvidence> evidence) {
  Claim claim;
  claim.id = 11;
  claim.claim = "the early-discharge PDFs follow (2/pi)/(1+x^2)^2 (Eq. 15, fig. 5)";
  std::vector<Condition> conditions;
  std::string result = "displacements from the opening to the end of the early window: ";
  if (evidence.empty()) {
    claim.result = "no runs";
    claim.reason = "no orifice analysed";
    return claim;
  }
  for (const OrificeEvidence& e : evidence) {
    for (int a = 0; a < 2; ++a) {
      const PdfEvidence& p = e.early_pdf[a];
      const std::string label = d_name(e.orifice) + " " + kAxisName[a];
      if (!p.ok) {
        result += label + ": " + (p.message.empty() ? e.early.message : p.message) + "; ";
        conditions.push_back({label, Band::kUndecided});
        continue;
      }
      result += label + " (" + std::to_string(p.count) + "): q = " + format_estimate(p.q) +
                ", KS p vs Eq. 15 = " + format_number(p.ks_three_halves.p_value) +
                ", AD p = " + format_number(p.ad_three_halves.p_value) + "; ";
      conditions.push_back({label + " q in [1.25, 1.75]", in_band(p.q, 1.25, 1.75)});
      const double ks = p.ks_three_halves.p_value;
      conditions.push_back(
          {label + " KS p >= 0.01",
           ks >= 0.01 ? Band::kInside : (ks < 1e-3 ? Band::kOutside : Band::kUndecided)});
    }
  }
  claim.result = result;
  decide(claim, conditions,
         "for every orifice and axis the 95% interval of q inside [1.25, 1.75] (closer to 3/2 "
         "than to the Gaussian 1 or to 2), and the KS test of the sample (standardised by median "
         "and IQR) against (2/pi)/(1+x^2)^2 not rejecting at 0.01 (rejecting at 0.001 fails)",
         kMoreRuns);
  claim.figures = {"figures/fig5_pdf_early.png"};
  return claim;
}

Claim claim_flight_time(std::span<const OrificeEvidence> evidence) {
  Claim claim;
  claim.id = 12;
  claim.claim =
      "the ballistic flight time is three to four times the free-fall time (Sec. 3.1, "
      "discussion of fig. 4)";
  const OrificeEvidence* e = find(evidence, 16.0);
  if (e == nullptr) return missing(claim, 16.0);
  const StationaryMsd& s = e->stationary;
  if (!s.ok) {
    claim.result = "no stationary MSD: " + s.message;
    claim.reason = "the stationary regime could not be analysed";
    return claim;
  }
  std::vector<Condition> conditions;
  std::string result = "16 d, crossover time of the two-regime fit of MSD(tau) / sqrt(2d/g) = " +
                       format_number(kFreeFallTime) + " tau: ";
  for (int a = 0; a < 2; ++a) {
    const Estimate ratio = scaled(s.crossover_time[a], 1.0 / kFreeFallTime);
    result += std::string(kAxisName[a]) + ": t_c = " + format_estimate(s.crossover_time[a]) +
              " tau, ratio " + format_estimate(ratio) + "; ";
    conditions.push_back(
        {std::string(kAxisName[a]) + " ratio in [2.5, 4.5]", in_band(ratio, 2.5, 4.5)});
  }
  claim.result = result;
  decide(claim, conditions,
         "the flight time is the crossover time of the ballistic-to-diffusive fit of the 16 d "
         "stationary MSD, the free-fall time sqrt(2d/g) (falling one diameter from rest); the "
         "95% interval of their ratio inside [2.5, 4.5] (the numbers that round to 3 or 4), for "
         "x and z",
         kMoreRuns);
  claim.figures = {"figures/fig4_msd_vs_displacement.png"};
  return claim;
}

Claim claim_stationary_time_grows(std::span<const OrificeEvidence> evidence) {
  Claim claim;
  claim.id = 13;
  claim.claim =
      "the time to reach a stationary flow grows strongly as the orifice shrinks (Sec. 3.1, "
      "Sec. 4)";
  const OrificeEvidence* small = find(evidence, 3.8);
  const OrificeEvidence* mid = find(evidence, 11.0);
  const OrificeEvidence* big = find(evidence, 16.0);
  if (small == nullptr) return missing(claim, 3.8);
  if (mid == nullptr) return missing(claim, 11.0);
  if (big == nullptr) return missing(claim, 16.0);
  std::string result =
      "t_stat (mean vertical velocity of the tracked grains within "
      "max(3 sd, 10%) of its value over [T/2, T] from then on): ";
  for (const OrificeEvidence* e : {small, mid, big}) {
    result += d_name(e->orifice) + " " + format_estimate(e->t_stat) + " tau" +
              (e->t_stat_resolved ? "" : " (not reached before T/2: a lower bound)") + "; ";
  }
  std::vector<Condition> conditions;
  // A comparison with an orifice whose velocity noise hides its transient decides nothing.
  auto compare = [](const OrificeEvidence* a, const OrificeEvidence* b, double factor) {
    if (a->t_stat_noisy || b->t_stat_noisy) return Band::kUndecided;
    return above(difference(a->t_stat, scaled(b->t_stat, factor)), 0.0);
  };
  conditions.push_back({"t(3.8) > t(11)", compare(small, mid, 1.0)});
  conditions.push_back({"t(11) > t(16)", compare(mid, big, 1.0)});
  conditions.push_back({"t(3.8) > 2 t(16)", compare(small, big, 2.0)});
  if (!mid->t_stat_resolved || !big->t_stat_resolved) {
    conditions.push_back({"11 and 16 d stationary before T/2", Band::kUndecided});
  }
  for (const OrificeEvidence* e : {small, mid, big}) {
    if (e->t_stat_noisy) {
      conditions.push_back(
          {d_name(e->orifice) + " velocity noise (3 sd) below 30% of the flow", Band::kUndecided});
    }
  }
  claim.result = result;
  decide(claim, conditions,
         "t_stat(3.8) > t_stat(11) > t_stat(16) beyond 2 se each, and t_stat(3.8) > 2 "
         "t_stat(16) (\"strongly\": at least a factor 2 over the range); an unresolved small "
         "orifice counts as its lower bound",
         kMoreRuns + " A discharge long enough for every orifice to become stationary.");
  claim.figures = {"figures/fig1_velocity_field.png", "figures/fig_velocity_series.png"};
  return claim;
}

Claim claim_small_orifice_intermittent(std::span<const OrificeEvidence> evidence) {
  Claim claim;
  claim.id = 14;
  claim.claim =
      "the 3.8 d orifice gives intermittent flow, the larger ones do not (Sec. 3.1, after "
      "Zuriguel et al. 2005)";
  const OrificeEvidence* small = find(evidence, 3.8);
  if (small == nullptr) return missing(claim, 3.8);
  std::vector<Condition> conditions;
  std::string result = small->flow.method + ": ";
  for (const OrificeEvidence& e : evidence) {
    result += d_name(e.orifice) + " F = " + format_estimate(e.flow.fano) + ", rate " +
              format_number(e.flow.rate) + "/tau, empty bins " +
              format_number(e.flow.paused_fraction.value) + "; ";
    if (std::abs(e.orifice - 3.8) < 1e-6) {
      conditions.push_back({"3.8 d intermittent (F > 1)", above(e.flow.fano, 1.0)});
    } else {
      conditions.push_back(
          {d_name(e.orifice) + " not intermittent (F <= 1)", in_band(e.flow.fano, 0.0, 1.0)});
    }
  }
  claim.result = result;
  decide(claim, conditions,
         "the Fano factor of the exit counts (1 for a Poisson stream; bursts and pauses make "
         "it > 1) above 1 beyond 2 se for 3.8 d, and at most 1 within 2 se for the larger "
         "orifices",
         kMoreRuns);
  return claim;
}

std::vector<Claim> silo_claims(std::span<const OrificeEvidence> evidence,
                               const std::filesystem::path& report_dir,
                               bool full) {
  write_silo_figures(evidence, report_dir / "figures");
  std::vector<Claim> claims = {claim_gaussian_velocity_profile(evidence),
                               claim_ballistic_to_diffusive(evidence),
                               claim_small_orifice_superdiffusive(evidence),
                               claim_early_msd_four_thirds(evidence),
                               claim_stationary_pdfs(evidence),
                               claim_early_pdf_three_halves(evidence),
                               claim_flight_time(evidence),
                               claim_stationary_time_grows(evidence),
                               claim_small_orifice_intermittent(evidence)};
  if (!full) {
    for (Claim& c : claims) {
      if (c.verdict == Verdict::kInconclusive) c.reason += " (quick mode: 2 runs of 2000 grains)";
    }
  }
  // Only figures that were written are listed.
  for (Claim& c : claims) {
    std::vector<std::string> present;
    for (const std::string& f : c.figures) {
      if (std::filesystem::exists(report_dir / f)) present.push_back(f);
    }
    c.figures = present;
  }
  return claims;
}

}  // namespace anomdiff::validation
