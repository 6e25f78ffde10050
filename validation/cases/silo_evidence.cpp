#include "validation/cases/silo_evidence.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include "core/errors.hpp"
#include "nlde/qgaussian.hpp"
#include "stats/drift.hpp"
#include "stats/log_lags.hpp"
#include "stats/msd.hpp"
#include "validation/cases/silo_flow_evidence.hpp"

namespace anomdiff::validation {

namespace {

constexpr int kMsdPoints = 24;           // log-spaced lags of the stationary MSD fits
constexpr int kExponentLags = 12;        // lags of the early gamma fit (stats' default count)
constexpr double kEarlyFitStart = 0.02;  // [d] two paper samples: below, the grains start from rest
constexpr long kMinStationaryFrames = 200;  // caps the stride for slow (small-orifice) flows
constexpr int kPdfBins = 48;                // on [-6, 6] sd: 4 bins per sd
constexpr double kPdfRange = 6.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The entries of `curve` whose lag is one of `lags`.
AxisCurve pick(const stats::MsdCurve& curve, const std::vector<long>& lags, double speed) {
  AxisCurve c;
  for (long lag : lags) {
    const auto it = std::lower_bound(curve.lags.begin(), curve.lags.end(), lag);
    if (it == curve.lags.end() || *it != lag) continue;
    const auto i = static_cast<std::size_t>(it - curve.lags.begin());
    if (!(curve.msd[i] > 0.0)) continue;
    c.tau.push_back(curve.tau[i]);
    c.msd.push_back(curve.msd[i]);
    c.mean_displacement.push_back(speed * curve.tau[i]);
  }
  return c;
}

constexpr int kLagsPerDecade = 16;    // the stationary curves: 8 points per half-decade fit
constexpr double kSlopeWindow = 0.5;  // [decades] of lag of each slope fit (claim 8)

// kMsdPoints log-spaced lags for the fits, with kLagsPerDecade per decade for the slopes.
std::vector<long> stationary_lags(long max_lag) {
  const int dense = std::max(
      2,
      static_cast<int>(std::lround(std::log10(static_cast<double>(max_lag)) * kLagsPerDecade)) + 1);
  std::vector<long> lags = stats::log_spaced_lags(1, max_lag, dense);
  const std::vector<long> fit = stats::log_spaced_lags(1, max_lag, kMsdPoints);
  lags.insert(lags.end(), fit.begin(), fit.end());
  std::sort(lags.begin(), lags.end());
  lags.erase(std::unique(lags.begin(), lags.end()), lags.end());
  return lags;
}

// The smallest slope of least-squares power laws over windows of kSlopeWindow decades (one
// window starting at every point that leaves a whole window): a single local slope from two
// points is as noisy as those points, and its minimum over a curve picks the noise.
double min_window_slope(const stats::MsdCurve& c) {
  double best = kNaN;
  const double span = std::log(10.0) * kSlopeWindow;
  for (std::size_t a = 0; a < c.tau.size(); ++a) {
    const double la = std::log(c.tau[a]);
    if (std::log(c.tau.back()) - la < span - 1e-9) break;
    double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
    for (std::size_t b = a; b < c.tau.size() && std::log(c.tau[b]) - la <= span + 1e-9; ++b) {
      if (!(c.msd[b] > 0.0)) continue;
      const double x = std::log(c.tau[b]), y = std::log(c.msd[b]);
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
      n += 1.0;
    }
    if (n < 3.0) continue;
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    best = std::isnan(best) ? slope : std::min(best, slope);
  }
  return best;
}

// The curve up to (not including) the first lag whose survival is below kMinSurvival.
// The first `keep` lags of a curve.
stats::MsdCurve first_lags(stats::MsdCurve c, std::size_t keep) {
  c.lags.resize(keep);
  c.tau.resize(keep);
  c.msd.resize(keep);
  c.pairs.resize(keep);
  c.mean_displacement.resize(keep);
  return c;
}

stats::MsdCurve surviving_prefix(const WindowStartCurve& w, long* max_lag) {
  std::size_t keep = 0;
  while (keep < w.survival.size() && w.survival[keep] >= kMinSurvival) ++keep;
  stats::MsdCurve c = first_lags(w.curve, keep);
  if (max_lag != nullptr) *max_lag = keep > 0 ? c.lags.back() : 0;
  return c;
}

stats::MsdCurve up_to(const stats::MsdCurve& c, long max_lag) {
  std::size_t keep = 0;
  while (keep < c.lags.size() && c.lags[keep] <= max_lag) ++keep;
  return first_lags(c, keep);
}

// The tracks of one reading: re-integrated without the mean flow, or the raw ones (per lag).
stats::TrackSet removed_for(const stats::TrackSet& raw, FlowRemoval removal, const WindowBox& w) {
  stats::TrackSet r = raw;
  if (removal == FlowRemoval::kStripVelocity) remove_flow_profile(r, kFlowCell, &w);
  if (removal == FlowRemoval::kWindowMean) remove_window_mean(r, w);
  return r;
}

// |<v_y>| of the one-frame steps that start inside the window (a followed grain below it moves
// faster and is not the window's flow).
double window_speed(const stats::TrackSet& raw, const WindowBox& w) {
  double sum = 0.0, n = 0.0;
  for (const stats::Track& t : raw.tracks) {
    for (std::size_t k = 0; k + 1 < t.y.size(); ++k) {
      if (!w.contains(t.x[k], t.y[k])) continue;
      sum += t.y[k + 1] - t.y[k];
      n += 1.0;
    }
  }
  if (!(n > 0.0)) {
    throw InvalidParameter("window_speed", "steps", 0.0, "no step starts inside the window");
  }
  return std::abs(sum / n) / raw.frame_dt;
}

struct CurveFits {
  AxisCurve curve;
  stats::LocalSlope slope;
  stats::CrossoverFit cross, tcross;
  double min_slope = kNaN;
};

CurveFits fits_of(const stats::MsdCurve& c, long max_lag, double speed) {
  CurveFits f;
  f.curve = pick(c, stats::log_spaced_lags(1, max_lag, kMsdPoints), speed);
  f.cross = stats::fit_two_regimes(f.curve.mean_displacement, f.curve.msd);
  f.tcross = stats::fit_two_regimes(f.curve.tau, f.curve.msd);
  f.slope = stats::local_slope(c, 8);
  f.min_slope = min_window_slope(c);
  return f;
}

// The stationary MSD of one reading from the runs' stationary tracks (strided), pooled and per
// run (the run-to-run scatter of every fitted number).
StationaryMsd stationary_reading(std::span<const stats::TrackSet> stat,
                                 std::span<const RunData> runs,
                                 FlowRemoval removal,
                                 long max_lag,
                                 double speed,
                                 std::span<const double> run_speed) {
  StationaryMsd s;
  s.removal = removal;
  const std::vector<long> lags = stationary_lags(max_lag);
  std::vector<WindowStartSums> pooled, window_only;
  std::vector<std::vector<WindowStartSums>> each(stat.size());
  for (stats::Axis axis : stats::kAxes) {
    StartSelection starts;
    starts.last = std::numeric_limits<long>::max();
    starts.strip = kFlowCell;
    pooled.emplace_back(axis, removal, lags, starts);
    starts.window_only = true;
    window_only.emplace_back(axis, removal, lags, starts);
  }
  for (std::size_t r = 0; r < stat.size(); ++r) {
    const stats::TrackSet removed = removed_for(stat[r], removal, runs[r].window);
    for (stats::Axis axis : stats::kAxes) {
      const int a = static_cast<int>(axis);
      StartSelection starts;
      starts.window = runs[r].window;
      starts.last = std::numeric_limits<long>::max();
      starts.strip = kFlowCell;
      WindowStartSums one(axis, removal, lags, starts);
      one.add(stat[r], removed);
      pooled[a].add(one);
      each[r].push_back(std::move(one));
      starts.window_only = true;
      WindowStartSums cut(axis, removal, lags, starts);
      cut.add(stat[r], removed);
      window_only[a].add(cut);
    }
  }
  const double frame_dt = stat[0].frame_dt;
  for (stats::Axis axis : stats::kAxes) {
    const int a = static_cast<int>(axis);
    const WindowStartCurve all = pooled[a].curve(frame_dt);
    long usable = 0;
    const stats::MsdCurve c = surviving_prefix(all, &usable);
    if (usable < 4) {
      throw InvalidParameter(
          "stationary MSD", "lags", static_cast<double>(usable),
          "fewer than 4 lags keep " + format_number(kMinSurvival) + " of their starts");
    }
    s.max_lag_time = frame_dt * static_cast<double>(usable);
    s.survival_at_max_lag[a] = all.survival[c.lags.size() - 1];
    const WindowStartCurve cut = window_only[a].curve(frame_dt);
    for (std::size_t i = 0; i < cut.curve.lags.size(); ++i) {
      if (cut.curve.lags[i] != usable) continue;
      s.window_only_msd_ratio[a] = cut.curve.msd[i] / c.msd.back();
      s.window_only_survival[a] = cut.survival[i];
    }
    const CurveFits f = fits_of(c, usable, speed);
    s.curve[a] = f.curve;
    s.slope[a] = f.slope;
    s.crossover[a] = f.cross;
    s.time_crossover[a] = f.tcross;
    std::vector<double> gs, gl, cd, ct, ms;
    for (std::size_t r = 0; r < each.size(); ++r) {
      try {
        const CurveFits o =
            fits_of(up_to(each[r][a].curve(frame_dt).curve, usable), usable, run_speed[r]);
        gs.push_back(o.cross.gamma_short);
        gl.push_back(o.cross.gamma_long);
        cd.push_back(o.cross.tau_crossover);
        ct.push_back(o.tcross.tau_crossover);
        ms.push_back(o.min_slope);
      } catch (const std::exception&) {
        // a run without pairs at these lags adds no scatter
      }
    }
    s.gamma_short[a] = combine(f.cross.gamma_short, kNaN, gs);
    s.gamma_long[a] = combine(f.cross.gamma_long, kNaN, gl);
    s.crossover_displacement[a] = combine(f.cross.tau_crossover, kNaN, cd);
    s.crossover_time[a] = combine(f.tcross.tau_crossover, kNaN, ct);
    s.min_slope[a] = combine(f.min_slope, kNaN, ms);
  }
  s.ok = true;
  return s;
}

// test_three_halves: the KS and AD tests against Eq. 15 (claim 11, the early PDFs only: the CDF
// in long double costs most of the analysis on the stationary samples of 10^6 values).
PdfEvidence pdf_evidence(const std::vector<double>& d,
                         std::span<const std::vector<double>> runs,
                         double lag_time,
                         double speed,
                         bool test_three_halves) {
  PdfEvidence e;
  e.lag_time = lag_time;
  e.mean_displacement = speed * e.lag_time;
  try {
    e.count = static_cast<long>(d.size());
    e.fit = stats::fit_qgaussian_ml(d);
    std::vector<double> per_run;
    for (const std::vector<double>& run : runs) {
      try {
        per_run.push_back(stats::fit_qgaussian_ml(run).q);
      } catch (const std::exception&) {
        per_run.push_back(kNaN);  // a run with too few displacements adds no scatter
      }
    }
    e.q = combine(e.fit.q, e.fit.q_err, per_run);
    const std::vector<double> u = stats::normalise_by_sd(d);
    // The tests against (2/pi)/(1+u^2)^2 standardise by the median and the interquartile range
    // matched to the law's: the law has an infinite fourth moment, so the sample sd converges
    // so slowly that sd-normalised samples of the true law were rejected by KS (p ~ 0.006 at
    // n = 2400 in tests/validation/silo_claims_test.cpp).
    const nlde::QGaussian three_halves = nlde::unit_variance_qgaussian(1.5);
    std::vector<double> sorted = d;
    std::sort(sorted.begin(), sorted.end());
    auto quantile_of = [&sorted](double p) {
      const double pos = p * static_cast<double>(sorted.size() - 1);
      const auto i = static_cast<std::size_t>(pos);
      const double f = pos - static_cast<double>(i);
      return i + 1 < sorted.size() ? sorted[i] * (1 - f) + sorted[i + 1] * f : sorted[i];
    };
    const double law_iqr = nlde::quantile(three_halves, 0.75) - nlde::quantile(three_halves, 0.25);
    const double sample_iqr = quantile_of(0.75) - quantile_of(0.25);
    if (test_three_halves && sample_iqr > 0.0) {
      const double median = quantile_of(0.5);
      std::vector<double> w;
      for (double v : d) w.push_back((v - median) * law_iqr / sample_iqr);
      e.ks_three_halves =
          stats::kolmogorov_smirnov_test(w, [&](double v) { return nlde::cdf(three_halves, v); });
      e.ad_three_halves = stats::anderson_darling_test(
          w, [&](double v) { return nlde::cdf(three_halves, v); },
          [&](double v) { return nlde::cdf_complement(three_halves, v); });
    }
    e.histogram = stats::linear_histogram(u, kPdfBins, -kPdfRange, kPdfRange);
    e.ok = e.fit.status == stats::FitStatus::kConverged;
    if (!e.ok) e.message = std::string("q fit: ") + e.fit.message;
  } catch (const std::exception& ex) {
    e.message = ex.what();
  }
  return e;
}

}  // namespace

double stationary_time(const VelocitySeries& series, double duration, bool* resolvable) {
  if (resolvable != nullptr) *resolvable = true;
  double sum = 0.0, sum_sq = 0.0, peak = 0.0;
  int n = 0;
  for (std::size_t b = 0; b < series.vy.size(); ++b) {
    if (series.t_end[b] > duration + 1e-9) continue;
    peak = std::max(peak, std::abs(series.vy[b]));
    if (series.t_start[b] < duration / 2 - 1e-9) continue;
    sum += series.vy[b];
    sum_sq += series.vy[b] * series.vy[b];
    ++n;
  }
  if (n < 2) return duration;
  const double mean = sum / n;
  const double sd = std::sqrt(std::max(0.0, (sum_sq - n * mean * mean) / (n - 1)));
  // A flow that stopped (a jam) is not a stationary flow.
  if (std::abs(mean) < 0.1 * peak) return duration;
  const double band = std::max(3.0 * sd, 0.1 * std::abs(mean));
  // Noise above 30% of the flow hides any transient smaller than that: no information.
  if (resolvable != nullptr) *resolvable = 3.0 * sd <= 0.3 * std::abs(mean);
  double t_stat = 0.0;
  for (std::size_t b = 0; b < series.vy.size(); ++b) {
    if (series.t_end[b] > duration + 1e-9) break;
    if (std::abs(series.vy[b] - mean) > band) t_stat = series.t_end[b];
  }
  return t_stat;
}

namespace {

// Stationary time per run, and the start of the stationary regime (every run stationary).
double stationary_start(OrificeEvidence& ev,
                        std::span<const RunData> runs,
                        std::span<const stats::TrackSet> raw) {
  ev.velocity = vertical_velocity_series(pool_runs(raw), kVelocityBin);
  double t_from = 0.0;
  ev.t_stat_resolved = true;
  for (const RunData& r : runs) {
    bool resolvable = true;
    const double t =
        stationary_time(vertical_velocity_series(r.tracks, kVelocityBin), r.duration, &resolvable);
    if (!resolvable) ev.t_stat_noisy = true;
    ev.t_stat_runs.push_back(t);
    t_from = std::max(t_from, t);
    if (t > r.duration / 2 - kVelocityBin + 1e-9) ev.t_stat_resolved = false;
  }
  double mean = 0.0;
  for (double t : ev.t_stat_runs) mean += t;
  mean /= static_cast<double>(ev.t_stat_runs.size());
  ev.t_stat = combine(mean, kVelocityBin / std::sqrt(12.0), ev.t_stat_runs);
  if (!ev.t_stat_resolved) {
    ev.notes.push_back(
        "a run did not reach a stationary flow before T/2 = " + format_number(ev.duration / 2) +
        " tau; its 'stationary' analyses use the second half");
    t_from = std::min(t_from, ev.duration / 2);
  }
  return t_from;
}

// Velocity field: per window (fig. 1) and the stationary average (claim 6).
void velocity_field_evidence(OrificeEvidence& ev,
                             std::span<const RunData> runs,
                             double orifice,
                             double t_from) {
  std::vector<std::vector<dem::VelocityFieldRow>> fields;
  for (const RunData& r : runs) fields.push_back(r.field);
  long windows = 0;
  for (const auto& f : fields) {
    for (const dem::VelocityFieldRow& c : f) windows = std::max(windows, c.window + 1);
  }
  for (long w = 0; w < windows; ++w) {
    std::vector<std::vector<dem::VelocityFieldRow>> per_run;
    FieldWindow fw;
    for (const auto& f : fields) {
      std::vector<dem::VelocityFieldRow> cells;
      for (const dem::VelocityFieldRow& c : f) {
        if (c.window != w) continue;
        cells.push_back(c);
        fw.t_start = c.t_start;
        fw.t_end = c.t_end;
      }
      per_run.push_back(std::move(cells));
    }
    fw.cells = average_field(per_run, -std::numeric_limits<double>::infinity());
    ev.field_windows.push_back(std::move(fw));
  }
  // Claim 6 on the whole silo's field: the Gaussian band must start within one orifice width of
  // the outlet (silo_velocity_profile.hpp); B's error also from the per-run fits over that band.
  ev.stationary_field = average_field(fields, t_from);
  double x_max = 0.0;
  for (const AveragedCell& c : ev.stationary_field) x_max = std::max(x_max, std::abs(c.x));
  x_max -= kFlowCell / 2;  // leave out the cells against the rough walls
  ev.profile = fit_velocity_profile(ev.stationary_field, x_max, orifice);
  if (!ev.profile.width.ok) return;
  const WidthGrowthFit& w = ev.profile.width;
  for (const auto& f : fields) {
    const std::vector<dem::VelocityFieldRow>* one = &f;
    const std::vector<ProfileRow> rows = fit_profile_rows(
        average_field(std::span<const std::vector<dem::VelocityFieldRow>>(one, 1), t_from), x_max);
    const WidthGrowthFit p = fit_width_growth(rows, w.y_low, w.y_high);
    ev.B_runs.push_back(p.ok ? p.B : kNaN);
  }
  ev.B = combine(w.B, w.B_err, ev.B_runs);
}

// The stationary tracks of every run from t_from, every ev.stride-th frame: the stride gives
// a mean displacement of kStepDisplacement per frame at the runs' mean speed in the window.
std::vector<stats::TrackSet> stationary_tracks(OrificeEvidence& ev,
                                               std::span<const RunData> runs,
                                               std::span<const stats::TrackSet> raw,
                                               double t_from,
                                               std::vector<double>& run_speed) {
  const long k_stat = std::lround(t_from / raw[0].frame_dt);
  std::vector<stats::TrackSet> stat_raw;
  for (std::size_t r = 0; r < raw.size(); ++r) {
    stat_raw.push_back(frame_range(raw[r], k_stat, raw[r].n_frames - 1));
    double v = kNaN;
    try {
      v = window_speed(stat_raw.back(), runs[r].window);
    } catch (const std::exception&) {
    }
    run_speed.push_back(v);
  }
  double sum = 0.0;
  int n = 0;
  for (double v : run_speed) {
    if (!std::isfinite(v)) continue;
    sum += v;
    ++n;
  }
  if (n > 0) ev.stationary_speed = sum / n;
  if (n == 0) ev.notes.push_back("no stationary step inside the window");
  const double per_frame = ev.stationary_speed * raw[0].frame_dt;
  const long max_stride = std::max(1L, (raw[0].n_frames - k_stat) / kMinStationaryFrames);
  ev.stride = per_frame > 0.0
                  ? std::clamp(std::lround(kStepDisplacement / per_frame), 1L, max_stride)
                  : max_stride;
  ev.frame_dt = raw[0].frame_dt * static_cast<double>(ev.stride);
  std::vector<stats::TrackSet> stat_strided;
  for (stats::TrackSet& r : stat_raw) {
    stat_strided.push_back(every_nth_frame(r, ev.stride));
    r = stats::TrackSet{};  // the strided copy is all that is needed from here on
  }
  return stat_strided;
}

// The stationary MSD under every reading of the mean flow (window_start_msd.hpp).
void stationary_readings(OrificeEvidence& ev,
                         std::span<const RunData> runs,
                         std::span<const stats::TrackSet> stat_strided,
                         const std::vector<double>& run_speed) {
  // The longest lag: half the stationary span, and no longer than every run follows its grains.
  long max_lag = std::max(2L, stat_strided[0].n_frames / 2);
  for (const RunData& r : runs) {
    if (r.follow_time > 0.0) {
      max_lag = std::min(max_lag, std::max(2L, std::lround(r.follow_time / ev.frame_dt)));
    }
  }
  for (FlowRemoval removal : kFlowRemovals) {
    StationaryMsd s;
    try {
      s = stationary_reading(stat_strided, runs, removal, max_lag, ev.stationary_speed, run_speed);
    } catch (const std::exception& e) {
      s.removal = removal;
      s.message = e.what();
    }
    ev.readings.push_back(std::move(s));
  }
  ev.stationary = ev.readings.front();
}

// Stationary PDFs over short and long windows (the default reading), from non-overlapping
// windows that start inside the trajectory window.
void stationary_pdfs(OrificeEvidence& ev,
                     std::span<const RunData> runs,
                     std::span<const stats::TrackSet> stat_strided) {
  if (!ev.stationary.ok || !(ev.stationary_speed > 0.0)) return;
  const long span = stat_strided[0].n_frames;
  const long usable = std::lround(ev.stationary.max_lag_time / ev.frame_dt);
  std::vector<stats::TrackSet> removed;
  for (std::size_t r = 0; r < stat_strided.size(); ++r) {
    removed.push_back(removed_for(stat_strided[r], FlowRemoval::kStripVelocity, runs[r].window));
  }
  for (int which = 0; which < 2; ++which) {
    const double target = which == 0 ? kShortDisplacement : kLongDisplacement;
    const long lag = std::max(1L, std::lround(target / (ev.stationary_speed * ev.frame_dt)));
    for (stats::Axis axis : stats::kAxes) {
      PdfEvidence& e =
          which == 0 ? ev.short_pdf[static_cast<int>(axis)] : ev.long_pdf[static_cast<int>(axis)];
      if (lag > span / 4 || lag > usable) {
        e.lag_time = ev.frame_dt * static_cast<double>(lag);
        e.mean_displacement = target;
        e.message = "the window of mean displacement " + format_number(target) + " d needs " +
                    format_number(e.lag_time) + " tau, more than " +
                    (lag > usable ? "the longest lag whose grains are followed"
                                  : "a quarter of the stationary span");
        continue;
      }
      std::vector<double> pooled;
      std::vector<std::vector<double>> per_run;
      for (std::size_t r = 0; r < stat_strided.size(); ++r) {
        StartSelection starts;
        starts.window = runs[r].window;
        starts.last = std::numeric_limits<long>::max();
        starts.stride = lag;  // non-overlapping windows
        per_run.push_back(window_start_displacements(stat_strided[r], removed[r], axis,
                                                     FlowRemoval::kStripVelocity, starts, lag));
        pooled.insert(pooled.end(), per_run.back().begin(), per_run.back().end());
      }
      e = pdf_evidence(pooled, per_run, ev.frame_dt * static_cast<double>(lag), ev.stationary_speed,
                       false);
    }
  }
}

// The early window: the strided tracks from the opening, and the frames until the pooled mean
// vertical displacement reaches kEarlyDisplacement (only lags whose ends are in the data for
// kMinSurvival of the grains of the opening). Sets early.lag_end, t_end, reached and returns
// the first fitted lag (from kEarlyFitStart of displacement on).
long early_window(OrificeEvidence& ev,
                  std::span<const stats::TrackSet> raw,
                  const stats::MsdOptions& aging,
                  std::vector<stats::TrackSet>& early_raw) {
  EarlyMsd& early = ev.early;
  // The pooled mean vertical displacement and the tracks left, per lag, summed over runs.
  std::vector<double> sum_dy, pairs;
  for (const stats::TrackSet& r : raw) {
    early_raw.push_back(every_nth_frame(r, ev.stride));
    const stats::MsdCurve c = stats::compute_msd(early_raw.back(), stats::Axis::kY, aging);
    if (sum_dy.size() < c.lags.size()) {
      sum_dy.resize(c.lags.size(), 0.0);
      pairs.resize(c.lags.size(), 0.0);
    }
    for (std::size_t i = 0; i < c.lags.size(); ++i) {
      sum_dy[i] += c.mean_displacement[i] * c.pairs[i];
      pairs[i] += c.pairs[i];
    }
  }
  long k_end = 0;
  std::vector<double> mean_dy(sum_dy.size(), 0.0);
  for (std::size_t i = 0; i < sum_dy.size(); ++i) {
    if (!(pairs[i] >= kMinSurvival * pairs.front())) break;
    mean_dy[i] = sum_dy[i] / pairs[i];
    k_end = static_cast<long>(i) + 1;
    if (std::abs(mean_dy[i]) >= kEarlyDisplacement) {
      early.reached = true;
      break;
    }
  }
  if (k_end < 4)
    throw InvalidParameter("early regime", "frames", static_cast<double>(k_end),
                           "need at least 4 frames from the opening");
  const auto i_end = static_cast<std::size_t>(k_end - 1);
  early.lag_end = k_end;
  early.t_end = ev.frame_dt * static_cast<double>(k_end);
  early.mean_displacement_end = std::abs(mean_dy[i_end]);
  if (!early.reached) {
    ev.notes.push_back("the early window ends at t = " + format_number(early.t_end) +
                       " tau with a mean displacement of " +
                       format_number(early.mean_displacement_end) + " d < 2 d");
  }
  long k_lo = 1;
  for (std::size_t i = 0; i < i_end; ++i) {
    if (std::abs(mean_dy[i]) >= kEarlyFitStart) break;
    k_lo = static_cast<long>(i) + 2;
  }
  return std::min(k_lo, k_end / 4);
}

// Both readings of the mean flow over the early window: one velocity per x strip (static), and
// the mean displacement of the grains of the same 2 d cell at each lag (per lag), which follows
// the acceleration from rest. The per-lag means are the ensemble's (every run's grains of a
// cell): the runs repeat one protocol, and a 2 d cell of one run holds ~4 grains, whose own
// motion would be a quarter of its mean. Each run's tracks, with those means removed, give its
// own gamma.
struct EarlyReadings {
  std::vector<stats::TrackSet> static_runs, per_lag_runs;
  stats::TrackSet pooled_static, pooled_per_lag;
};

EarlyReadings early_readings(std::span<const RunData> runs,
                             std::span<const stats::TrackSet> early_raw,
                             long k_end) {
  EarlyReadings e;
  std::vector<stats::TrackSet> early_cut;
  for (std::size_t r = 0; r < early_raw.size(); ++r) {
    stats::TrackSet cut = frame_range(early_raw[r], 0, k_end);
    stats::TrackSet st = cut;
    remove_flow_profile(st, kFlowCell, &runs[r].window);
    e.static_runs.push_back(std::move(st));
    early_cut.push_back(std::move(cut));
  }
  e.pooled_static = pool_runs(e.static_runs);
  e.pooled_per_lag = remove_mean_displacement_per_lag(pool_runs(early_cut), 0, kFlowCell);
  // Split back by run: the removal keeps the order of the tracks present at frame 0.
  std::size_t next = 0;
  for (const stats::TrackSet& r : early_cut) {
    stats::TrackSet one;
    one.t0 = r.t0;
    one.frame_dt = r.frame_dt;
    one.n_frames = r.n_frames;
    one.source = r.source;
    for (const stats::Track& t : r.tracks) {
      if (t.first_frame != 0) continue;
      one.tracks.push_back(e.pooled_per_lag.tracks.at(next++));
    }
    e.per_lag_runs.push_back(std::move(one));
  }
  return e;
}

// Early regime: from the opening until the mean vertical displacement reaches 2 d, for the
// grains inside the window at the opening (followed beyond it: every track present at frame
// 0 started inside).
void early_evidence(OrificeEvidence& ev,
                    std::span<const RunData> runs,
                    std::span<const stats::TrackSet> raw) {
  EarlyMsd& early = ev.early;
  stats::MsdOptions aging;
  aging.kind = stats::MsdKind::kAging;
  aging.reference_frame = 0;
  std::vector<stats::TrackSet> early_raw;
  const long k_lo = early_window(ev, raw, aging, early_raw);
  const long k_end = early.lag_end;
  const EarlyReadings e = early_readings(runs, early_raw, k_end);
  early_raw.clear();
  stats::ExponentOptions options;
  options.lags = stats::log_spaced_lags(std::max(1L, k_lo), k_end, kExponentLags);
  aging.max_lag = k_end;
  const double early_speed = early.mean_displacement_end / early.t_end;
  auto fit_all = [&](const stats::TrackSet& pooled, std::span<const stats::TrackSet> each,
                     stats::Axis axis, stats::ExponentFit& fit, Estimate& gamma) {
    fit = stats::fit_exponent(pooled, axis, aging, options);
    std::vector<double> per_run;
    for (const stats::TrackSet& r : each) {
      try {
        per_run.push_back(stats::fit_exponent(r, axis, aging, options).gamma);
      } catch (const std::exception&) {
        per_run.push_back(kNaN);
      }
    }
    gamma = combine(fit.gamma, fit.gamma_err, per_run);
  };
  double end_msd[2][2] = {{0, 0}, {0, 0}};  // [reading][axis]
  for (stats::Axis axis : stats::kAxes) {
    const int a = static_cast<int>(axis);
    const stats::MsdCurve curve = stats::compute_msd(e.pooled_per_lag, axis, aging);
    early.curve[a] = pick(curve, stats::log_spaced_lags(1, k_end, kMsdPoints), early_speed);
    fit_all(e.pooled_per_lag, e.per_lag_runs, axis, early.fit[a], early.gamma[a]);
    fit_all(e.pooled_static, e.static_runs, axis, early.fit_static[a], early.gamma_static[a]);
    if (!curve.msd.empty()) end_msd[0][a] = curve.msd.back();
    const stats::MsdCurve st = stats::compute_msd(e.pooled_static, axis, aging);
    if (!st.msd.empty()) end_msd[1][a] = st.msd.back();
  }
  if (end_msd[0][0] > 0.0) early.msd_ratio_z_over_x = end_msd[0][1] / end_msd[0][0];
  if (end_msd[1][0] > 0.0) early.msd_ratio_static = end_msd[1][1] / end_msd[1][0];
  early.ok = true;
  for (stats::Axis axis : stats::kAxes) {
    std::vector<std::vector<double>> per_run;
    for (const stats::TrackSet& r : e.per_lag_runs) {
      per_run.push_back(stats::displacements(r, axis, aging, k_end));
    }
    ev.early_pdf[static_cast<int>(axis)] =
        pdf_evidence(stats::displacements(e.pooled_per_lag, axis, aging, k_end), per_run,
                     early.t_end, early_speed, true);
  }
}

}  // namespace

OrificeEvidence analyse_runs(double orifice, std::span<const RunData> runs) {
  if (runs.empty()) throw InvalidParameter("analyse_runs", "runs", 0.0, "need at least one run");
  OrificeEvidence ev;
  ev.orifice = orifice;
  ev.runs = static_cast<int>(runs.size());
  ev.duration = std::numeric_limits<double>::infinity();
  for (const RunData& r : runs) ev.duration = std::min(ev.duration, r.duration);
  std::vector<stats::TrackSet> raw;
  for (const RunData& r : runs) raw.push_back(r.tracks);

  const double t_from = stationary_start(ev, runs, raw);
  velocity_field_evidence(ev, runs, orifice, t_from);
  {
    std::vector<double> run_speed;
    const std::vector<stats::TrackSet> stat_strided =
        stationary_tracks(ev, runs, raw, t_from, run_speed);
    stationary_readings(ev, runs, stat_strided, run_speed);
    stationary_pdfs(ev, runs, stat_strided);
  }
  try {
    early_evidence(ev, runs, raw);
  } catch (const std::exception& e) {
    ev.early.message = e.what();
  }

  // The exit stream (claims 13, 14), counted from the exit rate's t_stat; where the counting
  // noise does not resolve it, from the end of the first window that met the band at the
  // window's cap (T/4); without exits.csv, from the velocity's t_stat.
  ev.exit_rate = exit_rate_stationarity(runs, ev.duration);
  double flow_from = t_from;
  if (ev.exit_rate.ok) {
    flow_from = ev.exit_rate.t_stat.value + (ev.exit_rate.resolved ? 0.0 : ev.exit_rate.window / 2);
  }
  ev.flow = flow_evidence(runs, flow_from);
  return ev;
}

OrificeEvidence analyse_orifice(double orifice, std::span<const std::filesystem::path> run_dirs) {
  std::vector<RunData> runs;
  for (const auto& dir : run_dirs) runs.push_back(read_run(dir));
  return analyse_runs(orifice, runs);
}

}  // namespace anomdiff::validation
