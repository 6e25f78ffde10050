#include "stats/q_gamma_link.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "stats/fit_analysis.hpp"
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

FitSettings aging_settings() {
  FitSettings s;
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
  // gamma = 1 and q = 1: 2/(3-1) = 1 holds, so the 95% verdict should say "inconsistent" in 5%
  // of independent data sets. Over 100 seeds x 2 independent axes the number of rejections is
  // Binomial(200, 0.05) if the test is calibrated: mean 10, sd 3.08; at most 20 (+3.2 sd) and
  // at least 2 (-2.6 sd; a test that never rejects would also be wrong) fail by chance with
  // p < 5e-3 together.
  constexpr int kSeeds = 100;
  int rejections = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    const FitAnalysis a =
        analyse_tracks(brownian_tracks(300, 65, 1.0, 1.0, 7000 + static_cast<std::uint64_t>(seed)),
                       aging_settings());
    for (const AxisAnalysis& r : a.axes) {
      if (r.link.verdict == LinkVerdict::kRejected) ++rejections;
    }
  }
  std::printf("Brownian motion: link rejected in %d of %d axis verdicts at the 95%% level\n",
              rejections, 2 * kSeeds);
  EXPECT_LE(rejections, 20);
  EXPECT_GE(rejections, 2);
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
  FitSettings s = aging_settings();
  s.t_ref = 2.5;
  EXPECT_THROW((void)analyse_tracks(brownian_tracks(50, 65, 1.0, 1.0, 5), s),
               std::invalid_argument);
}

}  // namespace
}  // namespace anomdiff::stats
