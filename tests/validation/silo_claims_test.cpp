// The silo claims' verdicts are computed from the evidence: synthetic evidence (or synthetic
// runs with a known truth) that satisfies a claim gives "holds", evidence that clearly
// contradicts it gives "fails".
#include "validation/cases/silo_claims.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <set>
#include <vector>

#include "core/portable_random.hpp"
#include "nlde/qgaussian.hpp"
#include "validation/report.hpp"

namespace anomdiff::validation {
namespace {

Estimate make(double v, double e) {
  Estimate x;
  x.value = v;
  x.err = e;
  return x;
}

// Evidence of one orifice that satisfies every claim made about it.
OrificeEvidence agreeing(double orifice) {
  OrificeEvidence e;
  e.orifice = orifice;
  e.runs = 2;
  e.profile.ok = true;
  e.profile.band_ok = true;
  e.profile.width_from_band = true;
  e.profile.width.ok = true;
  e.profile.width.p_value = 0.5;
  e.B = make(2.2, 0.05);
  e.stationary.ok = true;
  const bool small = orifice < 5.0;
  for (int a = 0; a < 2; ++a) {
    e.stationary.gamma_short[a] = small ? make(1.4, 0.05) : make(2.0, 0.05);
    e.stationary.gamma_long[a] = small ? make(1.3, 0.05) : make(1.0, 0.05);
    e.stationary.crossover_displacement[a] = make(1.0, 0.2);
    e.stationary.crossover_time[a] = make(3.5 * kFreeFallTime, 0.1);
    e.stationary.min_slope[a] = make(1.3, 0.05);
    e.early.gamma[a] = make(4.0 / 3.0, 0.03);
    e.short_pdf[a].ok = e.long_pdf[a].ok = e.early_pdf[a].ok = true;
    e.short_pdf[a].q = make(1.4, 0.05);
    e.long_pdf[a].q = a == 0 ? make(1.0, 0.02) : make(1.3, 0.05);
    e.early_pdf[a].q = make(1.5, 0.05);
    e.early_pdf[a].ks_three_halves.p_value = 0.5;
  }
  e.early.ok = true;
  e.early.msd_ratio_z_over_x = 1.0;
  for (FlowRemoval removal : kFlowRemovals) {  // every reading of the mean flow agrees
    e.readings.push_back(e.stationary);
    e.readings.back().removal = removal;
  }
  e.t_stat = small ? make(10.0, 0.3) : orifice < 12.0 ? make(3.0, 0.3) : make(1.0, 0.3);
  e.t_stat_resolved = true;
  e.exit_rate.ok = e.exit_rate.resolved = e.exit_rate.reached = true;
  e.exit_rate.t_stat = e.t_stat;
  e.flow.fano = small ? make(2.0, 0.2) : make(0.5, 0.1);
  e.flow.fano_curve = {{4.0, small ? 16.0 : 200.0, 20, e.flow.fano}};
  e.flow.pause_ratio = small ? make(3.0, 0.4) : make(0.5, 0.1);
  return e;
}

std::vector<OrificeEvidence> agreeing_campaign() {
  return {agreeing(3.8), agreeing(11.0), agreeing(16.0)};
}

OrificeEvidence& of(std::vector<OrificeEvidence>& c, double orifice) {
  for (OrificeEvidence& e : c) {
    if (std::abs(e.orifice - orifice) < 1e-9) return e;
  }
  throw std::logic_error("no such orifice");
}

TEST(SiloClaims, AgreeingEvidenceHoldsEveryClaim) {
  const std::vector<OrificeEvidence> c = agreeing_campaign();
  EXPECT_EQ(claim_gaussian_velocity_profile(c).verdict, Verdict::kHolds);
  EXPECT_EQ(claim_ballistic_to_diffusive(c).verdict, Verdict::kHolds);
  EXPECT_EQ(claim_small_orifice_superdiffusive(c).verdict, Verdict::kHolds);
  EXPECT_EQ(claim_early_msd_four_thirds(c).verdict, Verdict::kHolds);
  EXPECT_EQ(claim_stationary_pdfs(c).verdict, Verdict::kHolds);
  EXPECT_EQ(claim_early_pdf_three_halves(c).verdict, Verdict::kHolds);
  EXPECT_EQ(claim_flight_time(c).verdict, Verdict::kHolds);
  EXPECT_EQ(claim_stationary_time_grows(c).verdict, Verdict::kHolds);
  EXPECT_EQ(claim_small_orifice_intermittent(c).verdict, Verdict::kHolds);
}

TEST(SiloClaims, ContradictingEvidenceFails) {
  auto changed = [](auto edit) {
    std::vector<OrificeEvidence> c = agreeing_campaign();
    edit(c);
    return c;
  };
  EXPECT_EQ(claim_gaussian_velocity_profile(changed([](auto& c) {
              of(c, 16).B = make(3.5, 0.1);
            })).verdict,
            Verdict::kFails);
  EXPECT_EQ(claim_gaussian_velocity_profile(changed([](auto& c) {
              of(c, 11).profile.width.p_value = 1e-9;
            })).verdict,
            Verdict::kFails);
  EXPECT_EQ(claim_gaussian_velocity_profile(changed([](auto& c) {
              of(c, 16).profile.band_ok = false;  // B in the band does not save it
            })).verdict,
            Verdict::kFails);
  EXPECT_EQ(claim_ballistic_to_diffusive(changed([](auto& c) {
              of(c, 16).stationary.gamma_long[1] = make(1.6, 0.05);
            })).verdict,
            Verdict::kFails);
  EXPECT_EQ(claim_small_orifice_superdiffusive(changed([](auto& c) {
              for (StationaryMsd& r : of(c, 3.8).readings) r.min_slope[0] = make(0.8, 0.05);
            })).verdict,
            Verdict::kFails);
  // One reading of the mean flow against the others: the verdict depends on the reading.
  const Claim split = claim_small_orifice_superdiffusive(
      changed([](auto& c) { of(c, 3.8).readings[1].min_slope[0] = make(0.8, 0.05); }));
  EXPECT_EQ(split.verdict, Verdict::kDependsOnReading) << split.reason;
  EXPECT_NE(split.result.find("window mean velocity"), std::string::npos) << split.result;
  EXPECT_EQ(claim_early_msd_four_thirds(changed([](auto& c) {
              of(c, 11).early.gamma[1] = make(1.0, 0.02);
            })).verdict,
            Verdict::kFails);
  EXPECT_EQ(claim_stationary_pdfs(changed([](auto& c) {
              of(c, 16).long_pdf[0].q = make(1.4, 0.05);
            })).verdict,
            Verdict::kFails);
  EXPECT_EQ(claim_early_pdf_three_halves(changed([](auto& c) {
              of(c, 3.8).early_pdf[0].q = make(1.0, 0.03);
            })).verdict,
            Verdict::kFails);
  EXPECT_EQ(claim_flight_time(changed([](auto& c) {
              of(c, 16).stationary.crossover_time[0] = make(1.0, 0.1);
            })).verdict,
            Verdict::kFails);
  EXPECT_EQ(claim_stationary_time_grows(changed([](auto& c) {
              of(c, 3.8).exit_rate.t_stat = make(1.0, 0.3);
              of(c, 16).exit_rate.t_stat = make(10.0, 0.3);
            })).verdict,
            Verdict::kFails);
  EXPECT_EQ(claim_small_orifice_intermittent(changed([](auto& c) {
              of(c, 3.8).flow.fano_curve[0].fano = make(0.5, 0.1);
              of(c, 3.8).flow.pause_ratio = make(0.5, 0.1);
            })).verdict,
            Verdict::kFails);
}

// What would decide an undecided claim comes from its errors (issue 11): a run-scatter error
// from 4 runs, 0.05 from the band's edge with se 0.05, needs 4 (2 x 0.05 / 0.05)^2 = 16 runs;
// an error without runs behind it gives no number.
TEST(SiloClaims, AnUndecidedClaimSaysHowManyRunsWouldDecideIt) {
  std::vector<OrificeEvidence> c = agreeing_campaign();
  Estimate near_edge = make(1.25, 0.05);
  near_edge.runs = 4;
  for (StationaryMsd& r : of(c, 16).readings) r.gamma_long[1] = near_edge;
  of(c, 16).stationary.gamma_long[1] = near_edge;
  const Claim claim = claim_ballistic_to_diffusive(c);
  EXPECT_EQ(claim.verdict, Verdict::kInconclusive);
  EXPECT_NE(claim.reason.find("about 16 runs per orifice"), std::string::npos) << claim.reason;
  of(c, 16).stationary.gamma_long[1].runs = 0;
  EXPECT_NE(claim_ballistic_to_diffusive(c).reason.find("is not known"), std::string::npos);
}

TEST(SiloClaims, UncertainOrMissingEvidenceIsInconclusive) {
  std::vector<OrificeEvidence> c = agreeing_campaign();
  of(c, 16).B = make(2.2, 0.5);  // too wide to decide
  EXPECT_EQ(claim_gaussian_velocity_profile(c).verdict, Verdict::kInconclusive);
  // A stationary time hidden by the counting noise decides no comparison, even a reversed one.
  std::vector<OrificeEvidence> noisy = agreeing_campaign();
  of(noisy, 3.8).exit_rate.t_stat = make(0.0, 0.3);
  of(noisy, 3.8).exit_rate.resolved = false;
  EXPECT_EQ(claim_stationary_time_grows(noisy).verdict, Verdict::kInconclusive);
  const std::vector<OrificeEvidence> only_small = {agreeing(3.8)};
  const Claim missing = claim_ballistic_to_diffusive(only_small);
  EXPECT_EQ(missing.verdict, Verdict::kInconclusive);
  EXPECT_NE(missing.reason.find("16"), std::string::npos);
}

// Synthetic runs with a known truth, through the whole analysis (analyse_runs).
constexpr int kTracks = 1200;
constexpr int kFrames = 400;        // the early window (2 d) is the first 200
constexpr double kDt = 0.01;        // [tau], the quick campaign's sample_dt
constexpr double kDrift = 1.0;      // [d/tau] downward: the early window (2 d) ends at 2 tau
constexpr double kAmplitude = 0.3;  // [d] of the anomalous paths a Z t^(2/3)

// anomalous: x_k = x0 + a Z (k dt)^(2/3), Z ~ the unit-variance q = 3/2 law, so that the aging
// MSD is a^2 t^(4/3) (gamma = 4/3) and every displacement from the opening follows
// (2/pi)/(1+u^2)^2 after normalisation; otherwise Brownian (gamma = 1, Gaussian).
RunData synthetic_run(bool anomalous, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const nlde::QGaussian law = nlde::unit_variance_qgaussian(1.5);
  RunData run;
  run.duration = kDt * kFrames;
  run.tracks.frame_dt = kDt;
  run.tracks.n_frames = kFrames;
  for (int i = 0; i < kTracks; ++i) {
    stats::Track t;
    t.id = i;
    const double x0 = -10.0 + 20.0 * core::uniform_open01(rng);
    const double y0 = 10.0 + 20.0 * core::uniform_open01(rng);
    const double zx = nlde::quantile(law, core::uniform_open01(rng));
    const double zy = nlde::quantile(law, core::uniform_open01(rng));
    double bx = 0.0, by = 0.0;
    for (int k = 0; k < kFrames; ++k) {
      const double time = kDt * k;
      if (anomalous) {
        bx = kAmplitude * zx * std::pow(time, 2.0 / 3.0);
        by = kAmplitude * zy * std::pow(time, 2.0 / 3.0);
      } else if (k > 0) {
        bx += std::sqrt(2 * 0.05 * kDt) * core::standard_normal(rng);
        by += std::sqrt(2 * 0.05 * kDt) * core::standard_normal(rng);
      }
      t.x.push_back(x0 + bx);
      t.y.push_back(y0 - kDrift * time + by);
    }
    run.tracks.tracks.push_back(std::move(t));
  }
  for (int b = 0; b < 4; ++b) {
    run.flow.push_back({static_cast<double>(b), b + 1.0, 20 + static_cast<long>(b % 3) - 1});
  }
  return run;
}

TEST(SiloEvidence, SyntheticAnomalousRunsHoldTheEarlyClaims) {
  const std::vector<RunData> runs = {synthetic_run(true, 11), synthetic_run(true, 12)};
  const std::vector<OrificeEvidence> ev = {analyse_runs(16.0, runs)};
  ASSERT_TRUE(ev[0].early.ok) << ev[0].early.message;
  EXPECT_TRUE(ev[0].early.reached);
  const Claim c9 = claim_early_msd_four_thirds(ev);
  EXPECT_EQ(c9.verdict, Verdict::kHolds) << c9.result << c9.reason;
  const Claim c11 = claim_early_pdf_three_halves(ev);
  EXPECT_EQ(c11.verdict, Verdict::kHolds) << c11.result << c11.reason;
}

TEST(SiloEvidence, SyntheticBrownianRunsFailTheEarlyClaims) {
  const std::vector<RunData> runs = {synthetic_run(false, 21), synthetic_run(false, 22)};
  const std::vector<OrificeEvidence> ev = {analyse_runs(16.0, runs)};
  ASSERT_TRUE(ev[0].early.ok) << ev[0].early.message;
  const Claim c9 = claim_early_msd_four_thirds(ev);
  EXPECT_EQ(c9.verdict, Verdict::kFails) << c9.result << c9.reason;
  const Claim c11 = claim_early_pdf_three_halves(ev);
  EXPECT_EQ(c11.verdict, Verdict::kFails) << c11.result << c11.reason;
}

// A stationary velocity field on the campaign's grid (2 d cells, x in [-24, 24], y = 1..59 above
// the outlet plane), kFieldWindows windows over the synthetic run with Gaussian noise of
// kFieldNoise per window. kGaussianThenPlug: Eq. 6 with B = 2.2 d and a virtual origin 3 d below
// the outlet up to y = 21, a plug (flat top of half-width 14 d, shear layers of 3 d) above;
// kPlug: that plug at every height (the middle of the campaign's silo).
enum class FieldShape { kGaussianThenPlug, kPlug };
constexpr int kFieldWindows = 10;
constexpr double kFieldNoise = 0.02;  // [d/tau]: cell means' se ~ 0.006, real runs' ~ 0.03

double plug_speed(double x) {
  constexpr double kHalfWidth = 14.0, kEdge = 3.0, kSpeed = 1.5;
  return kSpeed / 2 *
         (std::erf((kHalfWidth - x) / (std::sqrt(2.0) * kEdge)) +
          std::erf((kHalfWidth + x) / (std::sqrt(2.0) * kEdge)));
}

std::vector<dem::VelocityFieldRow> synthetic_field(FieldShape shape,
                                                   double duration,
                                                   std::uint64_t seed) {
  constexpr double kB = 2.2, kY0 = -3.0, kFlux = 40.0, kTopOfGaussian = 21.0;
  std::mt19937_64 rng(seed);
  std::vector<dem::VelocityFieldRow> cells;
  const double window = duration / kFieldWindows;
  for (int w = 0; w < kFieldWindows; ++w) {
    for (double y = 1.0; y < 60.0; y += 2.0) {
      for (double x = -24.0; x <= 24.0; x += 2.0) {
        const double variance = 2 * kB * (y - kY0);
        const bool gaussian = shape == FieldShape::kGaussianThenPlug && y <= kTopOfGaussian;
        const double speed = gaussian ? kFlux / std::sqrt(2 * std::numbers::pi * variance) *
                                            std::exp(-x * x / (2 * variance))
                                      : plug_speed(x);
        dem::VelocityFieldRow c;
        c.window = w;
        c.t_start = window * w;
        c.t_end = window * (w + 1);
        c.x = x;
        c.y = y;
        c.vy = -(speed + kFieldNoise * core::standard_normal(rng));
        c.samples = 50;
        cells.push_back(c);
      }
    }
  }
  return cells;
}

// The Gaussian holds near the outlet and the tracking window (y ~ 6-30 here) reaches the plug
// above it: claim 6 is decided on the near-outlet rows, where Eq. 6 holds. (The first analysis
// fitted the tracking window's heights, plug rows included, and failed this field.)
TEST(SiloEvidence, GaussianNearTheOutletHoldsClaimSixWhateverTheTrackingWindow) {
  std::vector<RunData> runs = {synthetic_run(true, 41), synthetic_run(true, 42)};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    runs[i].field = synthetic_field(FieldShape::kGaussianThenPlug, runs[i].duration, 51 + i);
  }
  const std::vector<OrificeEvidence> ev = {analyse_runs(11.0, runs), analyse_runs(16.0, runs)};
  const Claim c6 = claim_gaussian_velocity_profile(ev);
  EXPECT_EQ(c6.verdict, Verdict::kHolds) << c6.result << c6.reason;
}

// A plug at every height rejects the Gaussian everywhere: claim 6 fails. (The first analysis
// fitted the Gaussian width V(y) over the tracking window's heights; for this seed its slope came
// out <= 0, it called that "no fit" and returned inconclusive; the verdict here holds for any.)
TEST(SiloEvidence, APlugAtEveryHeightFailsClaimSix) {
  std::vector<RunData> runs = {synthetic_run(true, 43), synthetic_run(true, 44)};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    runs[i].field = synthetic_field(FieldShape::kPlug, runs[i].duration, 112 + i);
  }
  const std::vector<OrificeEvidence> ev = {analyse_runs(11.0, runs), analyse_runs(16.0, runs)};
  const Claim c6 = claim_gaussian_velocity_profile(ev);
  EXPECT_EQ(c6.verdict, Verdict::kFails) << c6.result << c6.reason;
}

TEST(SiloClaims, ReportHasClaimsSixToFourteenWithAllowedVerdicts) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "anomdiff_silo_claims_test";
  std::filesystem::remove_all(dir);
  const std::vector<RunData> runs = {synthetic_run(true, 31)};
  const std::vector<OrificeEvidence> ev = {analyse_runs(16.0, runs)};
  Report report;
  report.claims = silo_claims(ev, dir, "");
  const nlohmann::json claims = nlohmann::json::parse(claims_json(report));
  std::set<int> ids;
  for (const auto& c : claims.at("claims")) {
    ids.insert(c.at("id").get<int>());
    const std::string v = c.at("verdict").get<std::string>();
    EXPECT_TRUE(v == "holds" || v == "fails" || v == "inconclusive") << v;
    for (const auto& f : c.at("figures"))
      EXPECT_TRUE(std::filesystem::exists(dir / f.get<std::string>()));
  }
  EXPECT_EQ(ids, (std::set<int>{6, 7, 8, 9, 10, 11, 12, 13, 14}));
  // Every figure has its data and script beside it.
  EXPECT_TRUE(std::filesystem::exists(dir / "figures" / "fig6_early_msd.dat"));
  EXPECT_TRUE(std::filesystem::exists(dir / "figures" / "fig6_early_msd.gp"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace anomdiff::validation
