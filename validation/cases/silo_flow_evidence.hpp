// The exit stream of an orifice's runs (exits.csv) behind claims 13 and 14 (docs/validation.md,
// "Claim 13" and "Claim 14"):
//
//   stationary exit rate  the runs' exits pooled (all runs open at t = 0); late rate
//                         r = exits in [T/2, T] / (runs T/2); t_stat = W/2 + the first start s
//                         (grid of min(0.05, W/10) tau) from which the pooled rate over every
//                         span [s, u), u - s >= W, is >= 90% of r: the centre of the first window
//                         after which the rate stays in its band. W holds K = (z / 0.1)^2
//                         max(1, F_late) pooled exits, z = 2: a stationary window's 10% dip is
//                         2 sd of its count (F_late: the Fano factor of the late counts in bins
//                         of W, for streams noisier than Poisson). Spans from s rather than
//                         windows anywhere after s: a sliding window scans T/W windows and dips
//                         below any fixed band somewhere (it dated late noise, like the velocity
//                         test), while the margin of a span from s grows as 0.1 r L against a
//                         noise sqrt(r L). W > T/4: unresolved (the counting noise hides a 10%
//                         transient). The centre is unbiased for a rate smooth over W; a step
//                         is dated anywhere within W, so W/sqrt(12) is added to the bootstrap
//                         error (over runs, kBootstrapReplicas, fixed seed, sd sqrt(n/(n-1)));
//   Fano-factor curve     per run, over [max(t_from, first exit), T), the Fano factor of the
//                         counts in bins of kFanoBins (dem::flow_intermittency), the mean over
//                         runs with error max(delta method, run scatter);
//   pauses                gaps between consecutive exits longer than kPauseGaps of the run's mean
//                         gap, against a Poisson stream's (n - 1) e^-kPauseGaps.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "validation/cases/silo_estimate.hpp"
#include "validation/cases/silo_evidence.hpp"
#include "validation/cases/silo_run_data.hpp"

namespace anomdiff::validation {

inline constexpr double kRateBand = 0.9;   // stationary: the running rate >= 90% of the late rate
inline constexpr double kRateWindowZ = 2;  // the band's 10% is 2 sd of a window's count
inline constexpr int kBootstrapReplicas = 200;  // se of a bootstrap se: ~5%
inline constexpr std::uint64_t kBootstrapSeed = 20070524;
inline constexpr double kFanoBins[] = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0};  // [tau]
inline constexpr long kMinFanoBins = 4;      // per run, for a bin size to count
inline constexpr double kLargeBinGaps = 10;  // bins of >= 10 mean gaps show the stream's structure
inline constexpr double kPauseGaps = 5.0;    // a pause: a gap > 5 mean gaps (Poisson: e^-5 = 0.7%)
// "Not intermittent" needs the data to have been able to see intermittency: the upper 2 se limits
// of F at the largest large bin and of the pause ratio below 2 (a doubled count variance or a
// doubled number of pauses would have been seen).
inline constexpr double kIntermittentBound = 2.0;

// The stationary exit rate (header). Runs without exit times give ok = false. `duration` is the
// common span T (the shortest run). Throws InvalidParameter for no runs or duration <= 0.
[[nodiscard]] ExitRateStationarity exit_rate_stationarity(std::span<const RunData> runs,
                                                          double duration);

// The Fano factor at 1 tau and the paused fraction (both sources), and from exits.csv the Fano
// curve and the pauses, counted from t_from (the exit rate's t_stat).
[[nodiscard]] FlowEvidence flow_evidence(std::span<const RunData> runs, double t_from);

// kInside: intermittent (F above 1 beyond 2 se at the largest bin of >= kLargeBinGaps mean
// gaps, or more pauses than a Poisson stream beyond 2 se); kOutside: not intermittent (neither,
// and the limits of kIntermittentBound met); kUndecided otherwise. `why` (optional) gets the
// reason in words.
[[nodiscard]] Band intermittent(const FlowEvidence& flow, std::string* why = nullptr);

}  // namespace anomdiff::validation
