// Claims 13 and 14 from synthetic exit streams with a known truth (validation/cases/
// silo_flow_evidence.hpp): a Poisson stream whose rate relaxes as 1 - e^(-t/tau0) reaches 90% of
// its rate at tau0 ln 10; an on-off stream (bursts and pauses) is intermittent; a Poisson stream
// and a regular stream are not.
#include "validation/cases/silo_flow_evidence.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/portable_random.hpp"
#include "validation/cases/silo_claims.hpp"

namespace anomdiff::validation {
namespace {

constexpr double kT = 50.0;  // [tau] the full campaign's discharge

double exponential(double mean, std::mt19937_64& rng) {
  return -mean * std::log(core::uniform_open01(rng));
}

RunData run_of(std::vector<double> exits) {
  RunData r;
  r.dir = "synthetic";
  r.duration = kT;
  r.has_exit_times = true;
  r.exit_times = std::move(exits);
  return r;
}

// Poisson exits of rate rate (1 - e^(-t/tau0)) (tau0 = 0: stationary), by thinning.
RunData relaxing_poisson(double rate, double tau0, std::mt19937_64& rng) {
  std::vector<double> t;
  for (double s = exponential(1.0 / rate, rng); s < kT; s += exponential(1.0 / rate, rng)) {
    const double accept = tau0 > 0.0 ? 1.0 - std::exp(-s / tau0) : 1.0;
    if (core::uniform_open01(rng) < accept) t.push_back(s);
  }
  return run_of(std::move(t));
}

// A renewal stream of Gamma(shape) gaps of mean 1/rate (shape 1: Poisson; > 1: regular),
// switched off for pauses of mean `off` [tau] after bursts of mean `on` (off = 0: never).
RunData on_off(double rate, double shape, double on, double off, std::mt19937_64& rng) {
  std::vector<double> t;
  double s = 0.0;
  while (s < kT) {
    const double burst_end = off > 0.0 ? s + exponential(on, rng) : kT;
    for (s += core::gamma_variate(shape, rng) / (shape * rate); s < std::min(burst_end, kT);
         s += core::gamma_variate(shape, rng) / (shape * rate)) {
      t.push_back(s);
    }
    if (off > 0.0) s = burst_end + exponential(off, rng);
  }
  return run_of(std::move(t));
}

std::vector<RunData> runs_of(int n, auto make) {
  std::vector<RunData> runs;
  for (int i = 0; i < n; ++i) runs.push_back(make());
  return runs;
}

// A 1 - e^(-t/3) rise at 40 exits/tau, 20 runs: the rate reaches 90% at 3 ln 10 = 6.9 tau.
// t_stat (the centre of the first window) is unbiased for a rise smooth over W; its error holds
// the bootstrap's and the window's resolution: within 3 se.
TEST(ExitRateStationarity, DatesTheRiseOfARelaxingPoissonStream) {
  std::mt19937_64 rng(1);
  const auto runs = runs_of(20, [&] { return relaxing_poisson(40.0, 3.0, rng); });
  const ExitRateStationarity s = exit_rate_stationarity(runs, kT);
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_TRUE(s.resolved) << s.message;
  EXPECT_TRUE(s.reached);
  const double t90 = 3.0 * std::log(10.0);
  EXPECT_NEAR(s.late_rate, 40.0, 3 * std::sqrt(40.0 / (20 * kT / 2)));  // 3 Poisson se
  // K = 400 max(1, F) pooled exits; F of the late counts in 50 bins x 20 runs: 1 +- 0.05.
  EXPECT_NEAR(s.window, 400.0 / (20 * 40.0), 0.1);
  EXPECT_NEAR(s.t_stat.value, t90, 3 * s.t_stat.err) << format_estimate(s.t_stat);
  EXPECT_LT(s.t_stat.err, 1.5);  // 20 runs pin it to about a tau (~0.8 over replicas)
  // Grains out by t: 40 (t - 3 (1 - e^(-t/3))) per run, at the measured t_stat (+- 3 se).
  const double t = s.t_stat.value;
  EXPECT_NEAR(s.discharged.value, 40.0 * (t - 3.0 * (1.0 - std::exp(-t / 3.0))),
              3 * s.discharged.err + 3 * std::sqrt(40.0 * t / 20));
}

// A stationary Poisson stream is stationary from the first window (t_stat = W/2, within 2 se of
// 0). A late dip cannot date it: from a start s every span of >= W must keep 90%, and after the
// first window the count's margin grows as 0.1 r L against a noise sqrt(r L); a 2 sd miss of
// the first window moves the start by a fraction of W. 60 replicas of 5 runs: every t_stat
// <= 1.5 W.
TEST(ExitRateStationarity, AStationaryStreamIsStationaryFromTheStart) {
  std::mt19937_64 rng(2);
  for (int replica = 0; replica < 60; ++replica) {
    const auto runs = runs_of(5, [&] { return relaxing_poisson(40.0, 0.0, rng); });
    const ExitRateStationarity s = exit_rate_stationarity(runs, kT);
    ASSERT_TRUE(s.resolved) << s.message;
    EXPECT_LE(s.t_stat.value, 1.5 * s.window) << replica;
    EXPECT_LT(s.t_stat.value, 2 * s.t_stat.err) << replica;
  }
}

// The errors are honest: over 30 replicas of 20 runs, the mean t_stat lies within 3 of its
// standard errors (sd/sqrt(30)) of tau0 ln 10 and the mean reported error within 35% of the
// replicas' sd (the sd of a sd from 30 values: 13%), at the 3.8 d and 11 d orifices' rates.
TEST(ExitRateStationarity, ErrorsMatchTheSpreadOverReplicas) {
  std::mt19937_64 rng(9);
  for (const auto& rate_and_tau0 : {std::pair{40.0, 3.0}, std::pair{4.0, 8.0}}) {
    // Named, not bound: clang before 16 cannot capture a structured binding in a lambda.
    const double rate = rate_and_tau0.first, tau0 = rate_and_tau0.second;
    constexpr int kReplicas = 30;
    double sum = 0.0, sum_sq = 0.0, err_sum = 0.0;
    for (int k = 0; k < kReplicas; ++k) {
      const auto runs = runs_of(20, [&] { return relaxing_poisson(rate, tau0, rng); });
      const ExitRateStationarity s = exit_rate_stationarity(runs, kT);
      sum += s.t_stat.value;
      sum_sq += s.t_stat.value * s.t_stat.value;
      err_sum += s.t_stat.err;
    }
    const double mean = sum / kReplicas;
    const double sd = std::sqrt((sum_sq - kReplicas * mean * mean) / (kReplicas - 1));
    EXPECT_NEAR(mean, tau0 * std::log(10.0), 3 * sd / std::sqrt(kReplicas)) << rate;
    EXPECT_NEAR(err_sum / kReplicas, sd, 0.35 * sd) << rate;
  }
}

// 2 runs at 4 exits/tau: a 10% band needs 400 / 8 = 50 tau windows: unresolved, said so.
TEST(ExitRateStationarity, LowRatesAreUnresolved) {
  std::mt19937_64 rng(3);
  const auto runs = runs_of(2, [&] { return relaxing_poisson(4.0, 0.0, rng); });
  const ExitRateStationarity s = exit_rate_stationarity(runs, kT);
  EXPECT_TRUE(s.ok);
  EXPECT_FALSE(s.resolved);
  EXPECT_NE(s.message.find("T/4"), std::string::npos) << s.message;
  RunData no_exits;
  no_exits.duration = kT;
  const std::vector<RunData> old_runs = {no_exits};
  EXPECT_FALSE(exit_rate_stationarity(old_runs, kT).ok);
}

OrificeEvidence orifice_of(double orifice, double rate, double tau0, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto runs = runs_of(20, [&] { return relaxing_poisson(rate, tau0, rng); });
  OrificeEvidence e;
  e.orifice = orifice;
  e.runs = 20;
  e.exit_rate = exit_rate_stationarity(runs, kT);
  // The velocity's t_stat as the real runs gave it: noise hides the transient. The old claim 13
  // decided on it and was inconclusive here.
  e.t_stat.value = 0.0;
  e.t_stat.err = 0.3;
  e.t_stat_noisy = true;
  return e;
}

// Rises of 8, 3 and 1 tau (90% at 18.4, 6.9, 2.3 tau; se ~3.4, 0.8, 0.4 over replicas) at the
// campaign's rates: claim 13 holds on the exit rate; rises of 0.5, 2 and 6 tau: it fails.
TEST(ExitRateStationarity, ClaimThirteenHoldsOnSlowerRisesForSmallerOrifices) {
  const std::vector<OrificeEvidence> ev = {orifice_of(3.8, 4.0, 8.0, 11),
                                           orifice_of(11.0, 35.0, 3.0, 12),
                                           orifice_of(16.0, 70.0, 1.0, 13)};
  const Claim c = claim_stationary_time_grows(ev);
  EXPECT_EQ(c.verdict, Verdict::kHolds) << c.result << c.reason;
  const std::vector<OrificeEvidence> reversed = {orifice_of(3.8, 4.0, 0.5, 14),
                                                 orifice_of(11.0, 35.0, 2.0, 15),
                                                 orifice_of(16.0, 70.0, 6.0, 16)};
  const Claim r = claim_stationary_time_grows(reversed);
  EXPECT_EQ(r.verdict, Verdict::kFails) << r.result << r.reason;
}

const FanoPoint& at_bin(const FlowEvidence& f, double bin) {
  for (const FanoPoint& p : f.fano_curve) {
    if (std::abs(p.bin - bin) < 1e-9) return p;
  }
  throw std::logic_error("no such bin");
}

// Bursts of mean 10 tau at 5 exits/tau, regular within (Gamma(4) gaps), pauses of mean 3 tau
// between them, 20 runs: F grows with the bin, there are far more gaps > 5 mean gaps than a
// Poisson stream's, and the verdict is "intermittent".
TEST(FlowEvidence, BurstsAndPausesAreIntermittent) {
  std::mt19937_64 rng(4);
  const auto runs = runs_of(20, [&] { return on_off(5.0, 4.0, 10.0, 3.0, rng); });
  const FlowEvidence f = flow_evidence(runs, 0.0);
  ASSERT_EQ(f.fano_curve.size(), std::size(kFanoBins));
  const FanoPoint &lo = at_bin(f, 0.25), &hi = at_bin(f, 8.0);
  EXPECT_GT(hi.fano.value - lo.fano.value, 2 * std::hypot(hi.fano.err, lo.fano.err))
      << format_estimate(lo.fano) << " -> " << format_estimate(hi.fano);
  EXPECT_EQ(above(hi.fano, 1.0), Band::kInside) << format_estimate(hi.fano);
  EXPECT_EQ(above(f.pause_ratio, 1.0), Band::kInside) << format_estimate(f.pause_ratio);
  std::string why;
  EXPECT_EQ(intermittent(f, &why), Band::kInside) << why;
}

// Poisson streams at the 3.8 d orifice's rate, 20 runs: F = 1 at every bin (within 3 se: six
// bins), pauses as expected, "not intermittent". The old claim 14 asked F(1 tau) <= 1 beyond
// 2 se, which a Poisson stream (F = 1) can never show: it stayed undecided.
TEST(FlowEvidence, APoissonStreamIsNotIntermittentAtAnyBin) {
  std::mt19937_64 rng(5);
  const auto runs = runs_of(20, [&] { return on_off(5.0, 1.0, 0.0, 0.0, rng); });
  const FlowEvidence f = flow_evidence(runs, 0.0);
  ASSERT_EQ(f.fano_curve.size(), std::size(kFanoBins));
  for (const FanoPoint& p : f.fano_curve) {
    EXPECT_NEAR(p.fano.value, 1.0, 3 * p.fano.err) << p.bin << " tau";
  }
  EXPECT_NEAR(f.pause_ratio.value, 1.0, 3 * f.pause_ratio.err);
  std::string why;
  EXPECT_EQ(intermittent(f, &why), Band::kOutside) << why;
  EXPECT_NE(in_band(f.fano, 0.0, 1.0), Band::kInside);  // the old criterion: undecided
}

// The false-alarm rate: F at the largest large bin (8 tau) and the pause count are one-sided
// 2 se tests (2.3% each), so at most ~4.6% of Poisson streams are called intermittent. 100
// replicas of 10 runs: at most 10 (P(>= 11 | 4.6%) < 1%), and most called not intermittent.
TEST(FlowEvidence, PoissonStreamsAreRarelyCalledIntermittent) {
  std::mt19937_64 rng(6);
  int called = 0, cleared = 0;
  for (int replica = 0; replica < 100; ++replica) {
    const auto runs = runs_of(10, [&] { return on_off(5.0, 1.0, 0.0, 0.0, rng); });
    const Band b = intermittent(flow_evidence(runs, 0.0));
    if (b == Band::kInside) ++called;
    if (b == Band::kOutside) ++cleared;
  }
  EXPECT_LE(called, 10);
  EXPECT_GE(cleared, 70);
}

// A regular stream (Gamma(4) gaps) at the 16 d orifice's rate, 2 runs: F well below 1 and few
// long gaps: not intermittent.
TEST(FlowEvidence, ARegularStreamIsNotIntermittent) {
  std::mt19937_64 rng(7);
  const auto runs = runs_of(2, [&] { return on_off(70.0, 4.0, 0.0, 0.0, rng); });
  const FlowEvidence f = flow_evidence(runs, 5.0);
  EXPECT_NEAR(f.t_from, 5.0, 1e-12);
  EXPECT_LT(at_bin(f, 1.0).fano.value, 0.5);
  EXPECT_LT(f.pause_ratio.value, 0.5);
  std::string why;
  EXPECT_EQ(intermittent(f, &why), Band::kOutside) << why;
}

// The claim from flow evidence: 3.8 d bursts and pauses, 11 and 16 d regular: holds.
TEST(FlowEvidence, ClaimFourteenHoldsForPausesOnlyAtTheSmallOrifice) {
  std::mt19937_64 rng(8);
  std::vector<OrificeEvidence> ev(3);
  const double orifices[] = {3.8, 11.0, 16.0};
  for (int i = 0; i < 3; ++i) {
    ev[i].orifice = orifices[i];
    const auto runs = runs_of(20, [&] {
      return i == 0 ? on_off(5.0, 4.0, 10.0, 3.0, rng) : on_off(30.0 * i, 4.0, 0.0, 0.0, rng);
    });
    ev[i].flow = flow_evidence(runs, 0.0);
  }
  const Claim c = claim_small_orifice_intermittent(ev);
  EXPECT_EQ(c.verdict, Verdict::kHolds) << c.result << c.reason;
}

}  // namespace
}  // namespace anomdiff::validation
