#include "validation/cases/silo_claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "validation/cases/silo_flow_evidence.hpp"
#include "validation/cases/silo_readings.hpp"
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

// A decision on an estimate and the runs per orifice that would make an undecided one decided:
// an error from r runs shrinks as 1/sqrt(r), and a band edge at distance d from the value is
// cleared (2 se < d) from r (2 se / d)^2 runs on (infinite when the value sits on the edge).
// Unknown (NaN) when the error is not a run-to-run scatter (fewer than 2 runs behind it).
struct Judgement {
  Judgement(Band b, double runs = 0.0) : band(b), runs_needed(runs) {}  // NOLINT: implicit
  Band band;
  double runs_needed;
};

double runs_needed(const Estimate& e, double distance) {
  if (e.runs < 2 || !e.known() || !(e.err > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  if (!(distance > 0.0)) return std::numeric_limits<double>::infinity();
  const double ratio = kDecisionZ * e.err / distance;
  return e.runs * ratio * ratio;
}

Judgement judged_in_band(const Estimate& e, double low, double high) {
  const Band b = in_band(e, low, high);
  const double d = e.value >= low && e.value <= high
                       ? std::min(e.value - low, high - e.value)
                       : std::min(std::abs(e.value - low), std::abs(e.value - high));
  return {b, b == Band::kUndecided ? runs_needed(e, d) : 0.0};
}

Judgement judged_above(const Estimate& e, double threshold) {
  const Band b = above(e, threshold);
  return {b, b == Band::kUndecided ? runs_needed(e, std::abs(e.value - threshold)) : 0.0};
}

// A condition on an estimate with a label, for the result text and the verdict.
struct Condition {
  std::string text;
  Band band;
  double runs_needed = 0.0;  // for an undecided band (Judgement); NaN: not computable
  // A band decided elsewhere: how many runs would decide it is not known.
  Condition(std::string t, Band b)
      : text(std::move(t)),
        band(b),
        runs_needed(b == Band::kUndecided ? std::numeric_limits<double>::quiet_NaN() : 0.0) {}
  Condition(std::string t, Judgement j)
      : text(std::move(t)), band(j.band), runs_needed(j.runs_needed) {}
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
  if (claim.verdict != Verdict::kInconclusive) return;
  // What would decide it, only where the errors say so: the runs per orifice after which every
  // undecided condition is decided if its value stays where it is.
  double most = 0.0;
  bool computable = true;
  for (const Condition& c : conditions) {
    if (c.band != Band::kUndecided) continue;
    if (std::isnan(c.runs_needed)) computable = false;
    most = std::max(most, c.runs_needed);
  }
  if (!computable) {
    claim.reason +=
        " Some undecided condition has no run-to-run error, so how many runs would "
        "decide it is not known.";
  } else if (std::isinf(most)) {
    claim.reason +=
        " An undecided value sits on its band's edge: more runs alone would not "
        "decide it.";
  } else {
    char text[160];
    std::snprintf(text, sizeof text,
                  " If the values stay where they are, about %.0f runs per orifice would decide "
                  "every undecided condition (errors shrink as 1/sqrt(runs)).",
                  std::ceil(most));
    claim.reason += text;
  }
  if (!deciding.empty()) claim.reason += " " + deciding;
}

Estimate difference(const Estimate& a, const Estimate& b) {
  Estimate d;
  d.value = a.value - b.value;
  d.err = std::hypot(a.err, b.err);
  d.runs = std::min(a.runs, b.runs);  // both errors shrink with the runs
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

// Where the stationary lags stop and what window-only tracks would have lost there (the
// survivor bias, window_start_msd.hpp).
std::string lag_note(const StationaryMsd& s) {
  return "; displacements start inside the window, lags to " + format_number(s.max_lag_time) +
         " tau (ends in the data for " + format_number(s.survival_at_max_lag[1]) +
         " of the starts; window-only tracks would keep " +
         format_number(s.window_only_survival[1]) + " of them, with MSD_z " +
         format_number(s.window_only_msd_ratio[1]) + " and MSD_x " +
         format_number(s.window_only_msd_ratio[0]) + " times the followed grains')";
}

// What decide() adds beyond the runs its errors call for (nothing by default).
const std::string kMoreRuns;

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
    const std::string d = d_name(orifice);
    if (!p.ok) {
      result += d + ": no profile (" + p.message + "); ";
      conditions.push_back({d + " profile rows tested", Band::kUndecided});
      continue;
    }
    result += d + ": " + describe(p) + (p.width_from_band ? "; B = " : "; B (for information) = ") +
              format_estimate(e->B) + " d; ";
    // A field that rejects the Gaussian near the outlet fails here, whatever B would be.
    conditions.push_back({d + " Gaussian on >= " + std::to_string(kMinGaussianBandRows) +
                              " consecutive rows from y <= " + format_number(orifice) + " d",
                          p.band_ok ? Band::kInside : Band::kOutside});
    if (!p.band_ok) continue;
    conditions.push_back({d + " band rows jointly Gaussian (p >= 0.001)",
                          p.width.p_value >= kRowGaussianP ? Band::kInside : Band::kOutside});
    conditions.push_back({d + " B in [1.8, 2.6]", p.width.ok && p.width_from_band
                                                      ? judged_in_band(e->B, 1.8, 2.6)
                                                      : Band::kUndecided});
  }
  claim.result = result;
  decide(claim, conditions,
         "for 11 and 16 d, the rows of the whole-silo stationary field scanned up from the "
         "outlet: the Gaussian (row chi^2 p >= 0.001) holds on a band of >= 5 consecutive rows "
         "(10 d) that starts within one orifice width of the outlet, jointly not rejected, and "
         "B from that band (virtual origin fitted) has its 95% interval (B +- 2 se) inside "
         "2.2 +- 2 x 0.2 d (the paper's +-0.2 taken as its standard error)",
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
                          judged_in_band(s.gamma_short[a], 1.7, 2.3)});
    conditions.push_back({std::string(kAxisName[a]) + " diffusive (slope in [0.7, 1.3])",
                          judged_in_band(s.gamma_long[a], 0.7, 1.3)});
    conditions.push_back({std::string(kAxisName[a]) + " crossover in [0.3, 3] d",
                          judged_in_band(s.crossover_displacement[a], 0.3, 3.0)});
  }
  result += "mean displacement range " +
            format_number(
                s.curve[1].mean_displacement.empty() ? 0.0 : s.curve[1].mean_displacement.front()) +
            "-" +
            format_number(
                s.curve[1].mean_displacement.empty() ? 0.0 : s.curve[1].mean_displacement.back()) +
            " d" + lag_note(s) + notes_of(*e);
  claim.result = result;
  decide(claim, conditions,
         "for x and z: the 95% intervals of the short-range slope inside 2 +- 0.3, of the "
         "long-range slope inside 1 +- 0.3, and of the crossover inside [0.3, 3] d (one "
         "diameter within half a decade)",
         "The diffusive side needs mean displacements well above 1 d (longer runs).");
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
  // The verdict under every documented reading of the mean flow (window_start_msd.hpp): where
  // they disagree the claim depends on the reading, and each figure is given.
  const std::string criterion =
      "for x and z: the smallest slope of power laws fitted over half-decade windows of lag "
      "above 1 beyond 2 se (superdiffusive at every scale), and the two-regime fit's change of "
      "slope within +-0.5 (no crossover: half the ballistic-to-diffusive change of 1); decided "
      "under each reading of the mean flow";
  std::string result, reasons;
  std::vector<Verdict> verdicts;
  for (const StationaryMsd& r : e->readings) {
    const std::string name = flow_removal_name(r.removal);
    if (!r.ok) {
      result += "[" + name + "] no MSD (" + r.message + "); ";
      continue;
    }
    std::vector<Condition> conditions;
    result += "[" + name + ", lags to " + format_number(r.max_lag_time) + " tau] ";
    for (int a = 0; a < 2; ++a) {
      const Estimate change = difference(r.gamma_short[a], r.gamma_long[a]);
      result += std::string(kAxisName[a]) + ": smallest half-decade slope " +
                format_estimate(r.min_slope[a]) + ", slope change at the fitted break " +
                format_estimate(change) + "; ";
      conditions.push_back({std::string(kAxisName[a]) + " every half-decade slope > 1",
                            judged_above(r.min_slope[a], 1.0)});
      conditions.push_back({std::string(kAxisName[a]) + " slope change within +-0.5",
                            judged_in_band(change, -0.5, 0.5)});
    }
    Claim one;
    decide(one, conditions, criterion, kMoreRuns);
    result += "verdict " + std::string(to_string(one.verdict)) + "; ";
    reasons += "[" + name + "] " + one.reason + " ";
    verdicts.push_back(one.verdict);
  }
  claim.result = result + notes_of(*e);
  if (verdicts.empty()) {
    claim.reason = "the stationary regime could not be analysed under any reading";
  } else {
    // Readings conflict when one holds and another fails; otherwise the default (first) one
    // decides and the others are listed.
    const bool conflict = decided_verdicts_conflict(verdicts);
    claim.verdict = conflict ? Verdict::kDependsOnReading : verdicts[0];
    claim.reason = (conflict ? std::string("the readings of the mean flow disagree. ")
                             : std::string("no reading of the mean flow contradicts another; "
                                           "the default (x-strip velocity) decides. ")) +
                   reasons;
  }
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
  std::string result =
      "aging MSD from the opening of the grains inside the window then (followed beyond it), "
      "gamma with sandwich/run-scatter errors; mean flow removed per lag (the mean displacement "
      "at that lag of the grains of all runs that started in the same 2 d cell: the flow "
      "accelerates), the static reading (one velocity per "
      "strip) in brackets: ";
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
              format_estimate(e.early.gamma[0]) + " [" + format_estimate(e.early.gamma_static[0]) +
              "], gamma_z " + format_estimate(e.early.gamma[1]) + " [" +
              format_estimate(e.early.gamma_static[1]) + "], MSD_z/MSD_x " +
              format_number(e.early.msd_ratio_z_over_x) + " [" +
              format_number(e.early.msd_ratio_static) + "]; ";
    for (int a = 0; a < 2; ++a) {
      conditions.push_back({d_name(e.orifice) + " gamma_" + kAxisName[a] + " in [7/6, 3/2]",
                            judged_in_band(e.early.gamma[a], 7.0 / 6.0, 1.5)});
    }
    conditions.push_back({d_name(e.orifice) + " MSD_z/MSD_x in [1/2, 2]",
                          judged_in_band(exact(e.early.msd_ratio_z_over_x), 0.5, 2.0)});
  }
  claim.result = result;
  for (const OrificeEvidence& e : evidence) claim.result += notes_of(e);
  decide(claim, conditions,
         "for every orifice and axis the 95% interval of gamma (mean flow removed per lag) "
         "inside [7/6, 3/2] (closer to 4/3 than to the diffusive 1 or to 5/3), and the two MSDs "
         "within a factor 2 at the end of the window (\"approximately equal\"); the static "
         "reading leaves the acceleration's residual in the MSD and is shown, not decided on",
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
          conditions.push_back(
              {label + " Gaussian (q in [0.9, 1.1])", judged_in_band(p.q, 0.9, 1.1)});
        } else {
          conditions.push_back({label + " fat-tailed (q > 1.1)", judged_above(p.q, 1.1)});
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
      conditions.push_back({label + " q in [1.25, 1.75]", judged_in_band(p.q, 1.25, 1.75)});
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
        {std::string(kAxisName[a]) + " ratio in [2.5, 4.5]", judged_in_band(ratio, 2.5, 4.5)});
  }
  claim.result = result + lag_note(s);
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
      "t_stat = the centre of the first window of W (holding 400 max(1, F) pooled exits) from "
      "whose start the exit rate of the runs pooled, over every span of >= W, stays >= 90% "
      "of its mean over [T/2, T]; "
      "cross-check: the mean vertical velocity of the tracked grains (1 tau bins within "
      "max(3 sd, 10%) of its late value): ";
  for (const OrificeEvidence* e : {small, mid, big}) {
    const ExitRateStationarity& r = e->exit_rate;
    result += d_name(e->orifice) + ": ";
    if (!r.ok) {
      result += "no exit rate (" + r.message + ")";
    } else {
      result += format_estimate(r.t_stat) + " tau, " + format_estimate(r.discharged) +
                " grains discharged per run (W = " + format_number(r.window) + " tau, late rate " +
                format_number(r.late_rate) + "/tau per run)";
      if (!r.resolved) result += " [unresolved: " + r.message + "]";
      if (r.resolved && !r.reached) result += " [not reached before T/2: a lower bound]";
    }
    result += "; velocity " + format_estimate(e->t_stat) + " tau" +
              (e->t_stat_noisy ? " (noisy)" : "") +
              (e->t_stat_resolved ? "" : " (not reached before T/2)") + ". ";
  }
  std::vector<Condition> conditions;
  // A comparison with an orifice whose counting noise hides its transient decides nothing.
  auto known = [](const OrificeEvidence* e) { return e->exit_rate.ok && e->exit_rate.resolved; };
  auto compare = [&known](const OrificeEvidence* a, const OrificeEvidence* b,
                          double factor) -> Judgement {
    if (!known(a) || !known(b)) return {Band::kUndecided, std::numeric_limits<double>::quiet_NaN()};
    return judged_above(difference(a->exit_rate.t_stat, scaled(b->exit_rate.t_stat, factor)), 0.0);
  };
  conditions.push_back({"t(3.8) > t(11)", compare(small, mid, 1.0)});
  conditions.push_back({"t(11) > t(16)", compare(mid, big, 1.0)});
  conditions.push_back({"t(3.8) > 2 t(16)", compare(small, big, 2.0)});
  if ((known(mid) && !mid->exit_rate.reached) || (known(big) && !big->exit_rate.reached)) {
    conditions.push_back({"11 and 16 d stationary before T/2", Band::kUndecided});
  }
  for (const OrificeEvidence* e : {small, mid, big}) {
    if (!known(e)) {
      conditions.push_back(
          {d_name(e->orifice) + " exit rate resolved to 10% (W <= T/4)", Band::kUndecided});
    }
  }
  claim.result = result;
  decide(claim, conditions,
         "t_stat of the exit rate: t(3.8) > t(11) > t(16) beyond 2 se each, and t(3.8) > 2 "
         "t(16) (\"strongly\": at least a factor 2 over the range); a small orifice not "
         "stationary before T/2 counts as its lower bound; errors by bootstrap over runs",
         "A discharge long enough for every orifice to become stationary.");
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
  std::string result = small->flow.method + ". ";
  for (const OrificeEvidence& e : evidence) {
    const FlowEvidence& f = e.flow;
    std::string why;
    const Band kind = intermittent(f, &why);
    result += d_name(e.orifice) + " (from " + format_number(f.t_from) + " tau, rate " +
              format_number(f.rate) + "/tau, mean gap " + format_number(f.mean_gap) + " tau): F(";
    std::string values;
    for (const FanoPoint& p : f.fano_curve) {
      result += (values.empty() ? "" : ", ") + format_number(p.bin);
      values += (values.empty() ? "" : ", ") + format_estimate(p.fano) + " [" +
                format_number(p.bin_gaps) + " gaps]";
    }
    result += " tau) = " + values + "; pauses > 5 mean gaps " + std::to_string(f.pauses) + " of " +
              std::to_string(f.gaps) + " gaps, Poisson " + format_number(f.pauses_poisson) +
              ", ratio " + format_estimate(f.pause_ratio) + ", longest gap " +
              format_number(f.longest_gap) + " mean gaps; " + why + ". ";
    if (std::abs(e.orifice - 3.8) < 1e-6) {
      conditions.push_back({"3.8 d intermittent", kind == Band::kInside    ? Band::kInside
                                                  : kind == Band::kOutside ? Band::kOutside
                                                                           : Band::kUndecided});
    } else {
      conditions.push_back(
          {d_name(e.orifice) + " not intermittent", kind == Band::kOutside  ? Band::kInside
                                                    : kind == Band::kInside ? Band::kOutside
                                                                            : Band::kUndecided});
    }
  }
  claim.result = result;
  decide(claim, conditions,
         "intermittent: at the largest bin of >= 10 mean gaps the Fano factor of the exit "
         "counts (1 for a Poisson stream) above 1 beyond 2 se, or the gaps longer than 5 mean "
         "gaps more numerous than a Poisson stream's (n - 1) e^-5 beyond 2 se; not "
         "intermittent: neither, with the 2 se upper limits of that F and of the pause ratio "
         "below 2. 3.8 d intermittent, the larger orifices not",
         kMoreRuns);
  return claim;
}

std::vector<Claim> silo_claims(std::span<const OrificeEvidence> evidence,
                               const std::filesystem::path& report_dir,
                               const std::string& campaign) {
  // A figure gnuplot could not draw is a warning, not a failure of the report: the verdicts do
  // not depend on it, and its data and script stay in figures/ to be drawn by hand.
  const SiloFigures figures = write_silo_figures(evidence, report_dir / "figures");
  if (!figures.not_drawn.empty()) {
    std::fprintf(stderr, "anomdiff: warning: %zu of %zu figures not drawn: %s\n",
                 figures.not_drawn.size(), figures.not_drawn.size() + figures.written.size(),
                 figures.not_drawn.front().c_str());
  }
  std::vector<Claim> claims = silo_claim_verdicts(evidence);
  mark_reading_dependence(claims, evidence);
  if (!campaign.empty()) {
    for (Claim& c : claims) {
      if (c.verdict == Verdict::kInconclusive) c.reason += " (runs analysed: " + campaign + ")";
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
