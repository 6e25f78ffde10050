#include "validation/cases/silo_flow_evidence.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.hpp"
#include "core/portable_random.hpp"
#include "dem/flow_intermittency.hpp"

namespace anomdiff::validation {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kFlowBin = 1.0;          // [tau] the Fano factor kept at one bin (= flow_bin)
constexpr double kPausedFraction = 10;    // paused fraction: time in gaps > 10 mean gaps (docs/dem)
constexpr double kWindowStep = 0.05;      // [tau] grid of window starts (or W/10, if smaller)
constexpr double kMaxWindowShare = 0.25;  // W <= T/4: resolved

// The exits of all runs before T, sorted, with the run of each, and the positions in them of
// the times the stationarity test reads (each the number of exits before that time).
struct PooledExits {
  std::vector<double> t;
  std::vector<std::size_t> run;
  double duration = 0.0, window = 0.0, step = 0.0;
  std::size_t half = 0, end = 0;                 // before T/2, before T
  std::vector<std::size_t> at_start, at_finish;  // before s_j, before s_j + W
};

std::size_t before(const PooledExits& p, double t) {
  return static_cast<std::size_t>(std::lower_bound(p.t.begin(), p.t.end(), t) - p.t.begin());
}

PooledExits pool_exits(std::span<const RunData> runs, double duration) {
  PooledExits p;
  p.duration = duration;
  std::vector<std::pair<double, std::size_t>> all;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::vector<double>& t = runs[i].exit_times;
    for (auto it = t.begin(); it != std::lower_bound(t.begin(), t.end(), duration); ++it) {
      all.emplace_back(*it, i);
    }
  }
  std::sort(all.begin(), all.end());
  for (const auto& [t, run] : all) {
    p.t.push_back(t);
    p.run.push_back(run);
  }
  p.end = p.t.size();
  p.half = before(p, duration / 2);
  return p;
}

void set_window(PooledExits& p, double window) {
  p.window = window;
  p.step = std::min(kWindowStep, window / 10);
  const auto last = static_cast<long>(std::floor((p.duration - window) / p.step + 1e-9));
  p.at_start.clear();
  p.at_finish.clear();
  for (long j = 0; j <= last; ++j) {
    const double s = p.step * static_cast<double>(j);
    p.at_start.push_back(before(p, s));
    p.at_finish.push_back(before(p, s + window));
  }
}

struct RateOutcome {
  double late_rate = 0.0;  // per run
  double t_stat = 0.0;
  double discharged = 0.0;  // per run, before t_stat
};

// t_stat of the runs taken `weight[run]` times each (the bootstrap's resample; 1 each for the
// data), for the window of set_window (header): the first start s of the grid from which
// N[s, u) >= c (u - s) for every u >= s + W, c = 90% of the late pooled rate. With
// D(t) = N(t) - c t: min over u >= s + W of D(u) >= D(s). Between exits D falls, so its minimum
// over [a, T] is at a, at T or just before an exit (D = N(e_i-) - c e_i): suffix minima of those
// make each start O(1). Returned: s + W/2, the centre of the first window (unbiased where the
// rate varies smoothly over W); T when no start qualifies.
RateOutcome stationary_from(const PooledExits& p, std::span<const double> weight) {
  RateOutcome o;
  double n = 0.0;
  for (double w : weight) n += w;
  std::vector<double> cum(p.end + 1, 0.0);  // cum[i]: weighted exits before the i-th
  for (std::size_t i = 0; i < p.end; ++i) cum[i + 1] = cum[i] + weight[p.run[i]];
  o.late_rate = (cum[p.end] - cum[p.half]) / (n * p.duration / 2);
  const double c = kRateBand * o.late_rate * n;
  std::vector<double> suffix_min(p.end + 1);
  suffix_min[p.end] = cum[p.end] - c * p.duration;
  for (std::size_t i = p.end; i-- > 0;) {
    suffix_min[i] = std::min(suffix_min[i + 1], cum[i] - c * p.t[i]);
  }
  o.t_stat = p.duration;
  for (std::size_t j = 0; j < p.at_start.size(); ++j) {
    const double s = p.step * static_cast<double>(j), u = s + p.window;
    const std::size_t k = p.at_finish[j];
    if (std::min(cum[k] - c * u, suffix_min[k]) >= cum[p.at_start[j]] - c * s) {
      o.t_stat = s + p.window / 2;
      break;
    }
  }
  o.discharged = cum[before(p, o.t_stat)] / n;
  return o;
}

// Mean over runs of the Fano factor of the counts in [T/2, T) in bins of W (NaN if none).
double late_fano(std::span<const RunData> runs, double duration, double window) {
  double sum = 0.0;
  int k = 0;
  for (const RunData& r : runs) {
    const dem::Intermittency in =
        dem::flow_intermittency(r.exit_times, duration / 2, duration, window, duration);
    if (!std::isfinite(in.fano_factor)) continue;
    sum += in.fano_factor;
    ++k;
  }
  return k > 0 ? sum / k : kNaN;
}

double sd_of(const std::vector<double>& v) {
  if (v.size() < 2) return kNaN;
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / static_cast<double>(v.size() - 1));
}

}  // namespace

ExitRateStationarity exit_rate_stationarity(std::span<const RunData> runs, double duration) {
  if (runs.empty()) {
    throw InvalidParameter("exit_rate_stationarity", "runs", 0.0, "need at least one run");
  }
  if (!(duration > 0.0)) {
    throw InvalidParameter("exit_rate_stationarity", "duration", duration, "must be > 0");
  }
  ExitRateStationarity s;
  for (const RunData& r : runs) {
    if (!r.has_exit_times) {
      s.message = r.dir.string() + " has no exits.csv";
      return s;
    }
  }
  PooledExits pooled = pool_exits(runs, duration);
  const auto n = static_cast<double>(runs.size());
  const double late = static_cast<double>(pooled.end - pooled.half) / (n * duration / 2);
  if (!(late > 0.0)) {
    s.message = "no exits in the second half [T/2, T]: the flow stopped";
    return s;
  }
  s.ok = true;
  // K pooled exits per window (header): 10% of K is kRateWindowZ sd of a count of variance F K.
  const double per_fano = std::pow(kRateWindowZ / (1.0 - kRateBand), 2);
  const double max_window = kMaxWindowShare * duration;
  double window = per_fano / (n * late);
  if (window <= max_window) {
    const double f = late_fano(runs, duration, window);
    s.late_fano = std::isfinite(f) ? std::max(1.0, f) : 1.0;
    window = per_fano * s.late_fano / (n * late);
  }
  s.resolved = window <= max_window;
  if (!s.resolved) {
    s.message = "a 10% band on the exit rate needs windows of " + format_number(window) + " tau (" +
                format_number(per_fano * s.late_fano) +
                " pooled exits), more than T/4 = " + format_number(max_window) +
                " tau: more runs or longer ones";
    window = max_window;
  }
  s.window = window;
  set_window(pooled, window);
  const std::vector<double> ones(runs.size(), 1.0);
  const RateOutcome whole = stationary_from(pooled, ones);
  s.late_rate = whole.late_rate;
  s.reached = whole.t_stat <= duration / 2 + 1e-9;

  // Bootstrap over runs (W fixed): the runs resampled with replacement, as weights.
  std::mt19937_64 rng(kBootstrapSeed);
  std::vector<double> t_boot, n_boot, weight(runs.size());
  for (int b = 0; b < kBootstrapReplicas && runs.size() >= 2; ++b) {
    std::fill(weight.begin(), weight.end(), 0.0);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      weight[std::min(runs.size() - 1, static_cast<std::size_t>(core::uniform_open01(rng) * n))] +=
          1.0;
    }
    const RateOutcome o = stationary_from(pooled, weight);
    if (!(o.late_rate > 0.0)) continue;
    t_boot.push_back(o.t_stat);
    n_boot.push_back(o.discharged);
  }
  s.replicas = static_cast<int>(t_boot.size());
  // sqrt(n/(n-1)): the bootstrap's sd of a mean is sd sqrt((n-1)/n) / sqrt(n).
  const double small_sample = runs.size() >= 2 ? std::sqrt(n / (n - 1.0)) : kNaN;
  // The window's resolution: a step in the rate is dated anywhere within W of its time.
  const double resolution = window / std::sqrt(12.0);
  s.t_stat.value = whole.t_stat;
  s.t_stat.err = std::isfinite(small_sample) ? std::hypot(sd_of(t_boot) * small_sample, resolution)
                                             : resolution;
  s.discharged.value = whole.discharged;
  // The grains out by t_stat: its resolution times the rate, with the bootstrap's scatter.
  const double count_resolution = s.late_rate * resolution;
  s.discharged.err = std::isfinite(small_sample)
                         ? std::hypot(sd_of(n_boot) * small_sample, count_resolution)
                         : count_resolution;
  s.t_stat.runs = s.discharged.runs = static_cast<int>(runs.size());
  if (runs.size() < 2) s.t_stat.runs = s.discharged.runs = 0;
  if (s.resolved && !s.reached) {
    s.message = "the exit rate is not stationary before T/2: t_stat is a lower bound";
  }
  return s;
}

namespace {

// One run's Fano factor of its exit counts, with its error, paused fraction and rate; NaN where
// the run has too few exits after t_from.
struct RunFano {
  double fano = kNaN, err = kNaN, paused = kNaN, rate = 0.0;
  bool used = false;
};

RunFano fano_from_exit_times(const RunData& run, double t_from) {
  RunFano r;
  if (run.exit_times.size() < 3 ||
      run.duration - std::max(run.exit_times.front(), t_from) < 2 * kFlowBin) {
    return r;
  }
  const double t0 = std::max(run.exit_times.front(), t_from);
  const double mean_gap =
      (run.exit_times.back() - t0) / static_cast<double>(run.exit_times.size() - 1);
  const dem::Intermittency in = dem::flow_intermittency(run.exit_times, t0, run.duration, kFlowBin,
                                                        kPausedFraction * std::max(mean_gap, 1e-9));
  r.fano = in.fano_factor;
  r.err = in.fano_factor_err;
  r.paused = in.paused_fraction;
  r.rate = in.rate;
  r.used = true;
  return r;
}

// Without exits.csv: flow_rate.csv's 1 tau bins, from the first bin with an exit at t_from on.
RunFano fano_from_bins(const RunData& run, double t_from) {
  RunFano r;
  std::vector<long> counts;
  bool started = false;
  for (const FlowBin& b : run.flow) {
    started = started || (b.discharged > 0 && b.t_start >= t_from - 1e-9);
    if (started && b.t_end <= run.duration + 1e-9) counts.push_back(b.discharged);
  }
  const auto n = static_cast<double>(counts.size());
  if (counts.size() < 3) return r;
  double sum = 0.0, sum_sq = 0.0, empty = 0.0;
  for (long c : counts) {
    sum += static_cast<double>(c);
    sum_sq += static_cast<double>(c) * static_cast<double>(c);
    if (c == 0) empty += 1.0;
  }
  const double mean = sum / n, var = (sum_sq - n * mean * mean) / (n - 1.0);
  r.rate = mean / kFlowBin;
  r.fano = mean > 0.0 ? var / mean : kNaN;
  r.err = mean > 0.0 ? var / mean * std::sqrt(2.0 / (n - 1.0)) : kNaN;
  r.paused = empty / n;
  r.used = true;
  return r;
}

// The runs' Fano factors and paused fractions, pooled (f.fano, f.paused_fraction, f.rate).
void pool_fano(FlowEvidence& f, std::span<const RunData> runs, double t_from) {
  std::vector<double> fano, fano_err, paused;
  double rate_sum = 0.0;
  for (const RunData& run : runs) {
    const RunFano r =
        f.from_exit_times ? fano_from_exit_times(run, t_from) : fano_from_bins(run, t_from);
    fano.push_back(r.fano);
    fano_err.push_back(r.err);
    paused.push_back(r.paused);
    if (r.used) rate_sum += r.rate;
  }
  int k = 0;
  double mean_f = 0.0, err_sq = 0.0, mean_p = 0.0;
  for (std::size_t i = 0; i < fano_err.size(); ++i) {
    if (!std::isfinite(fano_err[i]) || !std::isfinite(fano[i])) continue;
    mean_f += fano[i];
    err_sq += fano_err[i] * fano_err[i];
    mean_p += paused[i];
    ++k;
  }
  if (k > 0) {
    mean_f /= k;
    mean_p /= k;
    f.fano = combine(mean_f, std::sqrt(err_sq) / k, fano);
    f.paused_fraction = combine(mean_p, kNaN, paused);
    f.rate = rate_sum / k;
  }
  f.fano_runs = fano;
}

// A run's exits in [t_from, duration), with its mean gap.
struct ExitSpan {
  std::span<const double> exits;
  double t0, t1, mean_gap;
};

std::vector<ExitSpan> exit_spans(std::span<const RunData> runs, double t_from) {
  std::vector<ExitSpan> spans;
  for (const RunData& run : runs) {
    const std::vector<double>& t = run.exit_times;
    const auto first = std::lower_bound(t.begin(), t.end(), t_from);
    const auto end = std::lower_bound(first, t.end(), run.duration);
    if (end - first < 3) continue;
    const std::span<const double> e(first, end);
    spans.push_back(
        {e, e.front(), run.duration, (e.back() - e.front()) / static_cast<double>(e.size() - 1)});
  }
  return spans;
}

// The pauses (gaps longer than kPauseGaps mean gaps) against a Poisson stream's (claim 14).
void count_pauses(FlowEvidence& f, std::span<const ExitSpan> spans) {
  double gap_sum = 0.0;
  std::vector<double> ratio_runs;
  for (const ExitSpan& s : spans) {
    gap_sum += s.mean_gap;
    long pauses = 0;
    double longest = 0.0;
    for (std::size_t i = 1; i < s.exits.size(); ++i) {
      const double g = s.exits[i] - s.exits[i - 1];
      longest = std::max(longest, g);
      if (g > kPauseGaps * s.mean_gap) ++pauses;
    }
    const auto gaps = static_cast<long>(s.exits.size() - 1);
    const double expected = static_cast<double>(gaps) * std::exp(-kPauseGaps);
    f.gaps += gaps;
    f.pauses += pauses;
    f.pauses_poisson += expected;
    f.longest_gap = std::max(f.longest_gap, longest / s.mean_gap);
    ratio_runs.push_back(static_cast<double>(pauses) / expected);
  }
  f.mean_gap = gap_sum / static_cast<double>(spans.size());
  // Counting error of the pauses: Poisson, sqrt of the larger of the observed and the expected
  // count (under a Poisson stream the count is Poisson(E)); the run scatter if larger.
  const double pauses = static_cast<double>(f.pauses);
  f.pause_ratio =
      combine(pauses / f.pauses_poisson,
              std::sqrt(std::max(pauses, f.pauses_poisson)) / f.pauses_poisson, ratio_runs);
}

// The Fano factor against the bin width (claim 14).
void fano_curve(FlowEvidence& f, std::span<const ExitSpan> spans) {
  for (double bin : kFanoBins) {
    FanoPoint p;
    p.bin = bin;
    p.bin_gaps = bin / f.mean_gap;
    std::vector<double> values;
    double sum = 0.0, err2 = 0.0;
    int used = 0;
    for (const ExitSpan& s : spans) {
      const dem::Intermittency in =
          dem::flow_intermittency(s.exits, s.t0, s.t1, bin, kPauseGaps * s.mean_gap);
      if (in.bins < kMinFanoBins || !std::isfinite(in.fano_factor) ||
          !std::isfinite(in.fano_factor_err)) {
        continue;
      }
      values.push_back(in.fano_factor);
      sum += in.fano_factor;
      err2 += in.fano_factor_err * in.fano_factor_err;
      p.bins += in.bins;
      ++used;
    }
    if (used == 0) continue;
    p.fano = combine(sum / used, std::sqrt(err2) / used, values);
    f.fano_curve.push_back(p);
  }
}

}  // namespace

FlowEvidence flow_evidence(std::span<const RunData> runs, double t_from) {
  FlowEvidence f;
  f.t_from = t_from;
  f.from_exit_times =
      std::all_of(runs.begin(), runs.end(), [](const RunData& r) { return r.has_exit_times; });
  f.method =
      "from the exit rate's t_stat (unresolved: the end of its first window) on: Fano factor "
      "var/mean of the exit counts in bins of 0.25-8 tau, gaps longer than 5 mean gaps against "
      "a Poisson stream's";
  f.method += f.from_exit_times
                  ? " (exits.csv, dem::flow_intermittency: delta-method error)"
                  : " (no exits.csv: flow_rate.csv's 1 tau bins only, error F sqrt(2/(M-1)); "
                    "paused fraction = share of empty bins)";
  pool_fano(f, runs, t_from);
  if (!f.from_exit_times) return f;
  const std::vector<ExitSpan> spans = exit_spans(runs, t_from);
  if (spans.empty()) return f;
  count_pauses(f, spans);
  fano_curve(f, spans);
  return f;
}

Band intermittent(const FlowEvidence& flow, std::string* why) {
  auto say = [why](const std::string& text) {
    if (why != nullptr) *why = text;
  };
  if (flow.fano_curve.empty() || !flow.pause_ratio.known()) {
    say("no exit times: no Fano curve or pause count");
    return Band::kUndecided;
  }
  // The largest bin of >= kLargeBinGaps mean gaps: F there is closest to its plateau. One F
  // test and one pause test keep the false-alarm rate of a Poisson stream at ~2 x 2.3%.
  const FanoPoint* top = nullptr;
  for (const FanoPoint& p : flow.fano_curve) {
    if (p.bin_gaps >= kLargeBinGaps) top = &p;
  }
  if (top == nullptr) {
    say("no bin of >= 10 mean gaps with enough bins");
    return Band::kUndecided;
  }
  const bool excess = above(top->fano, 1.0) == Band::kInside;
  const std::string at = format_number(top->bin) + " tau";
  const bool pause_excess = above(flow.pause_ratio, 1.0) == Band::kInside;
  if (excess || pause_excess) {
    std::string text = "intermittent:";
    if (excess) text += " F(" + at + ") > 1 beyond 2 se";
    if (excess && pause_excess) text += ";";
    if (pause_excess) text += " pauses in excess of Poisson beyond 2 se";
    say(text);
    return Band::kInside;
  }
  const bool informative =
      top->fano.value + kDecisionZ * top->fano.err <= kIntermittentBound &&
      flow.pause_ratio.value + kDecisionZ * flow.pause_ratio.err <= kIntermittentBound;
  if (!informative) {
    say("undecided: no excess, but the 2 se upper limit of F(" + at +
        ") or of the pause ratio is above 2");
    return Band::kUndecided;
  }
  say("not intermittent: F(" + at +
      ") and the pause ratio not above 1 beyond 2 se, their 2 se upper limits below 2");
  return Band::kOutside;
}

}  // namespace anomdiff::validation
