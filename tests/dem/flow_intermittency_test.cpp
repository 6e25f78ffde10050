// Intermittency statistics (dem/flow_intermittency.hpp) on synthetic exit sequences whose
// answers are known: a Poisson process (Fano factor 1, and the delta-method error matches the
// spread over replicas), a regular sequence (Fano factor 0), and bursts separated by pauses
// (exact counts, gaps, pauses and Fano factor).
#include "dem/flow_intermittency.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/random.hpp"

namespace anomdiff::dem {
namespace {

constexpr double kRounding = 1e-12;  // sums of a few thousand doubles of order 1-100

std::vector<double> poisson_process(double rate, double t_end, std::uint64_t seed) {
  Random rng(seed);
  std::vector<double> t;
  double now = 0.0;
  while (true) {
    now += -std::log(1.0 - rng.uniform()) / rate;  // exponential gaps
    if (now >= t_end) return t;
    t.push_back(now);
  }
}

TEST(FlowIntermittency, PoissonProcessHasFanoFactorOne) {
  const double rate = 5.0, T = 2000.0, bin = 1.0;
  const std::vector<double> t = poisson_process(rate, T, 11);
  const Intermittency r = flow_intermittency(t, 0.0, T, bin, 10.0 / rate);
  std::printf("Poisson: %ld exits, rate %.4f, F = %.4f +- %.4f (sqrt(2/M) = %.4f), pauses %ld\n",
              r.exits, r.rate, r.fano_factor, r.fano_factor_err, std::sqrt(2.0 / r.bins), r.pauses);
  constexpr double kZ = 4.0;  // a deterministic seed; 4 sigma: the check is not a coin toss
  EXPECT_EQ(r.bins, 2000);
  EXPECT_NEAR(r.fano_factor, 1.0, kZ * r.fano_factor_err);
  EXPECT_NEAR(r.rate, rate, kZ * std::sqrt(rate / T));  // Poisson count error
  EXPECT_NEAR(r.mean_gap, 1.0 / rate, kZ / rate / std::sqrt(static_cast<double>(r.exits)));
  // The delta method gives 2/M for a Poisson process; its estimate scatters with the sample
  // moments: relative sd 0.15 measured over the 400 replicas below (M = 200, printed there),
  // sqrt(10) smaller at M = 2000: 0.048; 3 of them.
  constexpr double kErrTolerance = 0.15;
  EXPECT_NEAR(r.fano_factor_err / std::sqrt(2.0 / r.bins), 1.0, kErrTolerance);
  // P(gap > 10 mean gaps) = e^-10: expected 0.45 false pauses in 1e4 gaps; 3 or more has
  // probability 1.1e-2 (Poisson(0.45)), 5 or more 1.4e-4.
  EXPECT_LT(r.pauses, 5);
}

TEST(FlowIntermittency, PoissonErrorCoversTheSpreadOverReplicas) {
  // 400 replicas of M = 200 bins: |F - 1| < 2 err should hold in ~95.4 % of them.
  constexpr int kReplicas = 400;
  int covered = 0;
  double sum = 0.0, sum2 = 0.0, err_sum = 0.0, err_sum2 = 0.0;
  for (int k = 0; k < kReplicas; ++k) {
    const std::vector<double> t = poisson_process(4.0, 200.0, 1000 + k);
    const Intermittency r = flow_intermittency(t, 0.0, 200.0, 1.0, 2.5);
    covered += std::abs(r.fano_factor - 1.0) < 2.0 * r.fano_factor_err;
    sum += r.fano_factor;
    sum2 += r.fano_factor * r.fano_factor;
    err_sum += r.fano_factor_err;
    err_sum2 += r.fano_factor_err * r.fano_factor_err;
  }
  const double err_mean = err_sum / kReplicas;
  const double err_sd = std::sqrt(err_sum2 / kReplicas - err_mean * err_mean);
  const double mean = sum / kReplicas, sd = std::sqrt(sum2 / kReplicas - mean * mean);
  const double coverage = static_cast<double>(covered) / kReplicas;
  std::printf(
      "replicas: mean F %.4f, sd %.4f, err mean %.4f sd %.4f (sqrt(2/M) = %.4f), coverage(2 err) "
      "%.3f\n",
      mean, sd, err_mean, err_sd, std::sqrt(2.0 / 200.0), coverage);
  // Binomial sd of the coverage: sqrt(0.954 * 0.046 / 400) = 0.0105; 4 of them.
  constexpr double kCoverageTolerance = 4.0 * 0.0105;
  EXPECT_NEAR(coverage, 0.954, kCoverageTolerance);
  // The mean of F over 400 replicas: sd/sqrt(400) = 0.005; 4 of them.
  EXPECT_NEAR(mean, 1.0, 4.0 * sd / std::sqrt(kReplicas));
  // The reported error against the measured spread (sd of a sd estimate with 400 samples:
  // 1/sqrt(2 * 399) = 3.5 %, plus the spread of the error estimates themselves): 15 %.
  EXPECT_NEAR(err_sum / kReplicas / sd, 1.0, 0.15);
}

TEST(FlowIntermittency, RegularSequenceHasFanoFactorZero) {
  std::vector<double> t;
  for (int k = 0; k < 1000; ++k) t.push_back((k + 0.5) * 0.1);  // 10 per unit bin
  const Intermittency r = flow_intermittency(t, 0.0, 100.0, 1.0, 1.0);
  EXPECT_EQ(r.exits, 1000);
  EXPECT_EQ(r.bins, 100);
  EXPECT_NEAR(r.fano_factor, 0.0, kRounding);
  EXPECT_NEAR(r.fano_factor_err, 0.0, kRounding);
  EXPECT_NEAR(r.mean_gap, 0.1, kRounding);
  EXPECT_NEAR(r.longest_gap, 0.1, kRounding);
  EXPECT_EQ(r.pauses, 0);
  EXPECT_EQ(r.paused_fraction, 0.0);
}

TEST(FlowIntermittency, BurstsAndPausesAreCountedExactly) {
  // 20 bursts of 50 exits 0.1 tau apart (5 tau), each followed by 5 tau without exits.
  std::vector<double> t;
  for (int j = 0; j < 20; ++j) {
    for (int k = 0; k < 50; ++k) t.push_back(10.0 * j + (k + 0.5) * 0.1);
  }
  const double T = 200.0;
  const Intermittency r = flow_intermittency(t, 0.0, T, 5.0, 1.0);
  EXPECT_EQ(r.exits, 1000);
  EXPECT_NEAR(r.rate, 5.0, kRounding);
  // Gaps: 19 of 5.1 between bursts and 980 of 0.1 in them; boundary gaps 0.05 and 5.05.
  EXPECT_NEAR(r.mean_gap, (t.back() - t.front()) / 999.0, kRounding);
  EXPECT_NEAR(r.longest_gap, 5.1, kRounding);
  EXPECT_EQ(r.pauses, 20);
  EXPECT_NEAR(r.paused_fraction, (19 * 5.1 + 5.05) / T, kRounding);
  // Bins of 5 tau: counts 50, 0, 50, 0, ... (M = 40, mean 25): s^2 = 625 * 40/39.
  EXPECT_EQ(r.bins, 40);
  EXPECT_NEAR(r.fano_factor, 25.0 * 40.0 / 39.0, 1e3 * kRounding);
  // Bins of one period see no burst at all: F = 0. The Fano factor depends on the bin.
  EXPECT_NEAR(flow_intermittency(t, 0.0, T, 10.0, 1.0).fano_factor, 0.0, kRounding);
  // The window selects [t0, t1): the second burst alone.
  const Intermittency w = flow_intermittency(t, 10.0, 15.0, 1.0, 1.0);
  EXPECT_EQ(w.exits, 50);
  EXPECT_EQ(w.pauses, 0);
}

TEST(FlowIntermittency, EmptyAndBadInput) {
  const std::vector<double> none;
  const Intermittency r = flow_intermittency(none, 0.0, 4.0, 1.0, 1.0);
  EXPECT_EQ(r.exits, 0);
  EXPECT_EQ(r.longest_gap, 4.0);
  EXPECT_EQ(r.pauses, 1);
  EXPECT_EQ(r.paused_fraction, 1.0);
  EXPECT_TRUE(std::isnan(r.fano_factor));
  EXPECT_THROW((void)flow_intermittency(none, 1.0, 1.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW((void)flow_intermittency(none, 0.0, 1.0, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW((void)flow_intermittency(none, 0.0, 1.0, 1.0, -1.0), std::invalid_argument);
}

TEST(FlowIntermittency, ReadsExitsCsvAndNamesTheBadLine) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("anomdiff_exits_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  const auto good = dir / "exits.csv", bad = dir / "bad.csv", back = dir / "back.csv";
  std::ofstream(good) << "t,id\n0.5,17\n1.25,3\n";
  std::ofstream(bad) << "t,id\n0.5,17\n1.25\n";
  std::ofstream(back) << "t,id\n0.5,17\n0.25,3\n";
  EXPECT_EQ(read_exit_times(good), (std::vector<double>{0.5, 1.25}));
  auto message = [](const std::filesystem::path& p) {
    try {
      (void)read_exit_times(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(bad).find("bad.csv:3:"), std::string::npos) << message(bad);
  EXPECT_NE(message(back).find("back.csv:3: exit times must not decrease"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace anomdiff::dem
