#include "stats/q_gamma_link.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <utility>

#include "core/portable_random.hpp"
#include "stats/fit_analysis.hpp"
#include "stats/interval_coverage.hpp"
#include "stats/synthetic_tracks.hpp"

namespace anomdiff::stats {
namespace {

TEST(QGammaLink, PropagatesTheErrorOfQAndScoresTheDifference) {
  const LinkTest t = test_q_gamma_link(1.4, 0.03, 1.5, 0.04, 0.95);
  constexpr double kRounding = 1e-14;
  EXPECT_NEAR(t.gamma_predicted, 2.0 / 1.5, kRounding);
  EXPECT_NEAR(t.gamma_predicted_err, 2.0 * 0.04 / (1.5 * 1.5), kRounding);
  EXPECT_NEAR(t.z_score, (1.4 - 2.0 / 1.5) / std::hypot(0.03, 0.08 / 2.25), kRounding);
  EXPECT_NEAR(t.critical_z, 1.959963984540054, 1e-12);  // normal quantile to 1e-12
  EXPECT_TRUE(t.consistent);
  EXPECT_FALSE(test_q_gamma_link(2.0, 0.01, 1.0, 0.01).consistent);  // gamma_pred = 1, z ~ 89
  EXPECT_FALSE(test_q_gamma_link(1.0, 0.1, 1.8, 0.1).note.empty());  // infinite variance noted
  EXPECT_THROW((void)test_q_gamma_link(1.0, 0.1, 3.0, 0.1), std::invalid_argument);
}

// No verdict without errors: an infinite error used to give z = 0, "consistent".
TEST(QGammaLink, GivesNoVerdictWithoutFiniteErrors) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (const auto& [gamma_err, q_err] :
       {std::pair{0.03, kInf}, std::pair{kInf, 0.04}, std::pair{0.0, 0.04}}) {
    const LinkTest t = test_q_gamma_link(1.0, gamma_err, 1.0, q_err, 0.95);
    EXPECT_EQ(t.verdict, LinkVerdict::kUndetermined) << gamma_err << " " << q_err;
    EXPECT_FALSE(t.consistent);
    EXPECT_FALSE(t.undetermined_reason.empty());
  }
  LinkTest t = test_q_gamma_link(1.0, 0.03, 1.0, 0.04, 0.95);
  EXPECT_EQ(t.verdict, LinkVerdict::kConsistent);
  mark_undetermined(t, "q fit at the search bound of q");
  EXPECT_EQ(t.verdict, LinkVerdict::kUndetermined);
  EXPECT_EQ(t.undetermined_reason, "q fit at the search bound of q");
  mark_undetermined(t, "second reason");
  EXPECT_EQ(t.undetermined_reason, "q fit at the search bound of q; second reason");
  EXPECT_STREQ(link_verdict_name(t.verdict), "undetermined");
}

TEST(QGammaLink, SubtractsTheCovarianceOfGammaAndQ) {
  // gamma_pred rises with q: a positive correlation shrinks Var(gamma - gamma_pred) by
  // 2 rho sigma_gamma sigma_pred, a negative one widens it.
  const double sp = 2.0 * 0.04 / (1.5 * 1.5);
  for (double rho : {-0.6, 0.0, 0.6}) {
    const LinkTest t = test_q_gamma_link(1.4, 0.03, 1.5, 0.04, 0.95, rho);
    const double sigma = std::sqrt(0.03 * 0.03 + sp * sp - 2.0 * rho * 0.03 * sp);
    EXPECT_NEAR(t.z_score, (1.4 - 2.0 / 1.5) / sigma, 1e-14) << rho;
    EXPECT_EQ(t.gamma_q_correlation, rho);
  }
  EXPECT_THROW((void)test_q_gamma_link(1.4, 0.03, 1.5, 0.04, 0.95, 1.5), std::invalid_argument);
}

FitOptions aging_settings() {
  FitOptions s;
  s.kind = MsdKind::kAging;
  s.remove_drift = false;
  s.lags = {1, 2, 4, 8, 16, 32, 64};
  s.displacement_lag = 16;
  return s;
}

TEST(QGammaLink, IsRejectedForFractionalBrownianMotionWithGaussianIncrements) {
  // H = 2/3: gamma = 4/3 with Gaussian PDFs (q = 1), so 2/(3-q) = 1 != 4/3.
  const FitAnalysis a =
      analyse_tracks(fbm_tracks(1000, 65, 2.0 / 3.0, 1.0, 1.0, 99), aging_settings());
  for (const AxisAnalysis& r : a.axes) {
    std::printf("fBm H=2/3 axis %s: gamma %.4f +- %.4f, q %.4f +- %.4f, predicted %.4f, z %.2f\n",
                axis_name(r.axis), r.link.gamma, r.link.gamma_err, r.link.q, r.link.q_err,
                r.link.gamma_predicted, r.link.z_score);
    // gamma within 4 of its errors of 4/3, q within 4 of its errors of 1: both estimates right.
    EXPECT_LE(std::abs(r.exponent.gamma - 4.0 / 3.0), 4.0 * r.exponent.gamma_err);
    EXPECT_LE(std::abs(r.q_fit.q - 1.0), 4.0 * r.q_fit.q_err);
    EXPECT_FALSE(r.link.consistent);
    EXPECT_NE(r.link.basis.find("aging MSD"), std::string::npos);
  }
}

TEST(QGammaLink, HasItsNominalSizeOnBrownianMotion) {
  // gamma = 1 and q = 1: 2/(3-1) = 1 holds, so the 95% verdict should say "rejected" in 5%
  // of independent data sets. Over kSeeds x 2 independent axes the number of rejections is
  // Binomial(2 kSeeds, 0.05) if the test is calibrated; the band holds it with probability
  // 1 - 1e-3 (a test that never rejects would be wrong too).
  constexpr int kSeeds = 60;
  int rejections = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    FitOptions s = aging_settings();
    s.bootstrap = 100;
    const FitAnalysis a = analyse_tracks(
        brownian_tracks(300, 65, 1.0, 1.0, 7000 + static_cast<std::uint64_t>(seed)), s);
    for (const AxisAnalysis& r : a.axes) {
      if (r.link.verdict == LinkVerdict::kRejected) ++rejections;
    }
  }
  const BinomialBand band = binomial_acceptance_band(2 * kSeeds, 0.05, 1e-3);
  std::printf(
      "Brownian motion: link rejected in %d of %d axis verdicts at the 95%% level "
      "(band [%d, %d])\n",
      rejections, 2 * kSeeds, band.low, band.high);
  EXPECT_LE(rejections, band.high);
  EXPECT_GE(rejections, band.low);
}

TEST(QGammaLink, FalseRejectionRateOnNldeProcessDataIsAtMostItsLevel) {
  // Borland's process (stats/synthetic_tracks.hpp): gamma = 2/(3 - q) holds exactly and the
  // displacements from the source are q-Gaussian at every lag. With the track-bootstrap errors
  // and their correlation the 95% verdict must reject in at most 5% of the axis verdicts:
  // Binomial(2 x kSeeds, 0.05) if calibrated; the band's upper end (tail 5e-4) is the limit.
  constexpr int kSeeds = 40;
  for (double q : {1.2, 1.5}) {
    int rejections = 0, undetermined = 0;
    for (int seed = 0; seed < kSeeds; ++seed) {
      FitOptions s = aging_settings();
      s.lags = {1, 2, 3, 4, 6, 8, 11, 16, 23, 32};
      s.displacement_lag = 8;
      s.bootstrap = 100;
      s.threads = 1;
      const FitAnalysis a = analyse_tracks(
          nlde_process_tracks(300, 33, q, 1.0, 100, 12000 + static_cast<std::uint64_t>(seed)), s);
      for (const AxisAnalysis& r : a.axes) {
        if (r.link.verdict == LinkVerdict::kRejected) ++rejections;
        if (r.link.verdict == LinkVerdict::kUndetermined) ++undetermined;
      }
    }
    const BinomialBand band = binomial_acceptance_band(2 * kSeeds, 0.05, 1e-3);
    std::printf(
        "NLDE process q = %.2f: link rejected in %d of %d axis verdicts (band [%d, %d]), "
        "%d undetermined\n",
        q, rejections, 2 * kSeeds, band.low, band.high, undetermined);
    EXPECT_LE(rejections, band.high) << q;
    EXPECT_LE(undetermined, 2 * kSeeds / 10) << q;  // a verdict on nearly every axis
  }
}

TEST(FitAnalysis, FlagsANonRegularQAtOrBelowZero) {
  // Coverage of +-2 observed-information SE of q at n = 300 (stats/interval_coverage.hpp):
  // nominal 95.4% holds at q = 0.5. At q = -3 the support's edge moves with the parameters and
  // the theory behind the error fails (the issue measured 72%; printed here, not asserted,
  // since non-regular coverage can err either way). Such fits are flagged, with no verdict.
  const CoverageCount regular = q_error_coverage(0.5, 300, 100, 2.0, 300);
  const CoverageCount edge = q_error_coverage(-3.0, 300, 100, 2.0, 300);
  const BinomialBand band = binomial_acceptance_band(100, regular.nominal, 1e-3);
  std::printf("q +-2 SE coverage at n = 300: q = 0.5 %d/100, q = -3 %d/100 (band [%d, %d])\n",
              regular.inside, edge.inside, band.low, band.high);
  EXPECT_GE(regular.inside, band.low);
  EXPECT_LE(regular.inside, band.high);
  // Uniform displacements have q = 0 ... -inf: a fit at q <= 0 must be flagged.
  TrackSet s = brownian_tracks(300, 9, 1.0, 1.0, 4);
  std::mt19937_64 rng(8);
  for (Track& t : s.tracks) {
    for (std::size_t k = 1; k < t.x.size(); ++k) {
      t.x[k] = t.x[0] + (core::uniform_open01(rng) - 0.5) * static_cast<double>(k);
      t.y[k] = t.y[0] + (core::uniform_open01(rng) - 0.5) * static_cast<double>(k);
    }
  }
  FitOptions f = aging_settings();
  f.lags = {1, 2, 4, 8};
  f.displacement_lag = 4;
  f.bootstrap = 50;
  const FitAnalysis a = analyse_tracks(std::move(s), f);
  for (const AxisAnalysis& r : a.axes) {
    EXPECT_LE(r.q_fit.q, 0.0);
    EXPECT_FALSE(r.q_regular);
    EXPECT_EQ(r.link.verdict, LinkVerdict::kUndetermined);
    EXPECT_NE(r.link.undetermined_reason.find("q <= 0"), std::string::npos);
  }
}

TEST(FitAnalysis, ReportsTheMsdTheExponentWasFittedTo) {
  // Tracks of two lengths: the plotted MSD averages every track present at a lag, the fit only
  // those that cover all fitted lags; fitted_msd must be the latter's mean.
  TrackSet s = brownian_tracks(200, 65, 1.0, 1.0, 6);
  for (std::size_t i = 0; i < s.tracks.size(); i += 2) {
    s.tracks[i].x.resize(17);
    s.tracks[i].y.resize(17);
  }
  FitOptions f = aging_settings();
  f.lags = {1, 2, 4, 8, 16, 32};
  f.bootstrap = 20;
  const FitAnalysis a = analyse_tracks(s, f);
  const AxisAnalysis& r = a.axes.front();
  EXPECT_EQ(r.exponent.tracks_used, 100);
  ASSERT_EQ(r.fitted_msd.size(), f.lags.size());
  MsdOptions m;
  m.kind = MsdKind::kAging;
  const Eigen::MatrixXd rows = per_track_msd(s, Axis::kX, m, f.lags);
  for (std::size_t j = 0; j < f.lags.size(); ++j)
    EXPECT_DOUBLE_EQ(r.fitted_msd[j], rows.col(static_cast<Eigen::Index>(j)).mean());
  EXPECT_EQ(r.msd.pairs[1], 200);   // lag 2: every track
  EXPECT_EQ(r.msd.pairs[31], 100);  // lag 32: only the long ones
}

TEST(FitAnalysis, ParsesLagSpecifications) {
  EXPECT_EQ(parse_lags("1,4,2,4"), (std::vector<long>{1, 2, 4}));
  const std::vector<long> range = parse_lags("1:1000");
  EXPECT_EQ(range.front(), 1);
  EXPECT_EQ(range.back(), 1000);
  EXPECT_THROW((void)parse_lags("5:2"), std::invalid_argument);
  EXPECT_THROW((void)parse_lags("1,x"), std::invalid_argument);
  EXPECT_THROW((void)parse_lags("3"), std::invalid_argument);
}

TEST(FitAnalysis, RefusesATRefOffTheFrameGrid) {
  FitOptions s = aging_settings();
  s.t_ref = 2.5;
  EXPECT_THROW((void)analyse_tracks(brownian_tracks(50, 65, 1.0, 1.0, 5), s),
               std::invalid_argument);
}

}  // namespace
}  // namespace anomdiff::stats
