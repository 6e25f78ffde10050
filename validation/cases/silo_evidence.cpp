#include "validation/cases/silo_evidence.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include "dem/flow_intermittency.hpp"
#include "nlde/errors.hpp"
#include "nlde/qgaussian.hpp"
#include "stats/drift.hpp"
#include "stats/msd.hpp"

namespace anomdiff::validation {

namespace {

constexpr int kMsdPoints = 24;           // log-spaced lags of the stationary MSD fits
constexpr int kExponentLags = 12;        // lags of the early gamma fit (stats' default count)
constexpr double kEarlyFitStart = 0.02;  // [d] two paper samples: below, the grains start from rest
constexpr long kMinStationaryFrames = 200;  // caps the stride for slow (small-orifice) flows
constexpr int kPdfBins = 48;                // on [-6, 6] sd: 4 bins per sd
constexpr double kPdfRange = 6.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<long> log_lags(long lo, long hi, int count) {
  std::vector<long> lags;
  if (hi < lo) return lags;
  for (int i = 0; i < count; ++i) {
    const double f = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1);
    const long lag = std::lround(std::exp(std::log(static_cast<double>(lo)) * (1 - f) +
                                          std::log(static_cast<double>(hi)) * f));
    if (lags.empty() || lag > lags.back()) lags.push_back(lag);
  }
  return lags;
}

// MSD curve at the given lags (frames), from a curve holding lags 1..max.
AxisCurve pick(const stats::MsdCurve& curve, const std::vector<long>& lags, double speed) {
  AxisCurve c;
  for (long lag : lags) {
    const auto i = static_cast<std::size_t>(lag - 1);
    if (i >= curve.msd.size() || !(curve.msd[i] > 0.0)) continue;
    c.tau.push_back(curve.tau[i]);
    c.msd.push_back(curve.msd[i]);
    c.mean_displacement.push_back(speed * curve.tau[i]);
  }
  return c;
}

struct StationaryOne {
  AxisCurve curve[2];
  stats::LocalSlope slope[2];
  stats::CrossoverFit cross[2], tcross[2];
  double min_slope[2] = {kNaN, kNaN};
};

StationaryOne stationary_of(const stats::TrackSet& removed, double speed) {
  StationaryOne one;
  const long max_lag = std::max(2L, removed.n_frames / 2);
  stats::MsdOptions options;
  options.kind = stats::MsdKind::kTimeAveraged;
  options.max_lag = max_lag;
  const std::vector<long> lags = log_lags(1, max_lag, kMsdPoints);
  for (stats::Axis axis : stats::kAxes) {
    const int a = static_cast<int>(axis);
    const stats::MsdCurve curve = stats::compute_msd(removed, axis, options);
    one.curve[a] = pick(curve, lags, speed);
    one.cross[a] = stats::fit_two_regimes(one.curve[a].mean_displacement, one.curve[a].msd);
    one.tcross[a] = stats::fit_two_regimes(one.curve[a].tau, one.curve[a].msd);
    one.slope[a] = stats::local_slope(curve, 8);
    if (!one.slope[a].slope.empty()) {
      one.min_slope[a] = *std::min_element(one.slope[a].slope.begin(), one.slope[a].slope.end());
    }
  }
  return one;
}

stats::TrackSet remove_flow(stats::TrackSet tracks) {
  remove_flow_profile(tracks, kFlowCell);
  return tracks;
}

double speed_of(const stats::TrackSet& raw) { return std::abs(stats::mean_velocity(raw).vy); }

// Displacements over `lag` frames: stationary ones from non-overlapping windows (every lag-th
// frame, consecutive differences), early ones from the opening (aging).
std::vector<double> pdf_sample(const stats::TrackSet& tracks,
                               stats::Axis axis,
                               long lag,
                               bool early) {
  stats::MsdOptions options;
  if (early) {
    options.kind = stats::MsdKind::kAging;
    options.reference_frame = 0;
    return stats::displacements(tracks, axis, options, lag);
  }
  options.kind = stats::MsdKind::kTimeAveraged;
  return stats::displacements(every_nth_frame(tracks, lag), axis, options, 1);
}

PdfEvidence pdf_evidence(const stats::TrackSet& pooled,
                         std::span<const stats::TrackSet> runs,
                         stats::Axis axis,
                         long lag,
                         bool early,
                         double speed) {
  PdfEvidence e;
  e.lag_time = pooled.frame_dt * static_cast<double>(lag);
  e.mean_displacement = speed * e.lag_time;
  try {
    const std::vector<double> d = pdf_sample(pooled, axis, lag, early);
    e.count = static_cast<long>(d.size());
    e.fit = stats::fit_qgaussian_ml(d);
    std::vector<double> per_run;
    for (const stats::TrackSet& run : runs) {
      try {
        per_run.push_back(stats::fit_qgaussian_ml(pdf_sample(run, axis, lag, early)).q);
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
    if (sample_iqr > 0.0) {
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

constexpr double kFlowBin = 1.0;     // [tau] counting bins of the Fano factor (= flow_bin)
constexpr double kPauseGaps = 10.0;  // a pause: a gap longer than 10 mean gaps

FlowEvidence flow_evidence(std::span<const RunData> runs, double t_from) {
  FlowEvidence f;
  f.from_exit_times =
      std::all_of(runs.begin(), runs.end(), [](const RunData& r) { return r.has_exit_times; });
  f.method =
      "Fano factor var/mean of the exit counts in bins of 1 tau from max(first exit, "
      "t_stat) on";
  f.method += f.from_exit_times
                  ? " (exits.csv, dem::flow_intermittency: delta-method error; paused fraction = "
                    "time in gaps > 10 mean gaps)"
                  : " (flow_rate.csv's bins, error F sqrt(2/(M-1)); paused fraction = share of "
                    "empty bins)";
  std::vector<double> fano, fano_err, paused;
  double rate_sum = 0.0;
  for (const RunData& run : runs) {
    if (f.from_exit_times) {
      if (run.exit_times.size() < 3 ||
          run.duration - std::max(run.exit_times.front(), t_from) < 2 * kFlowBin) {
        fano.push_back(kNaN);
        fano_err.push_back(kNaN);
        paused.push_back(kNaN);
        continue;
      }
      const double t0 = std::max(run.exit_times.front(), t_from);
      const double mean_gap =
          (run.exit_times.back() - t0) / static_cast<double>(run.exit_times.size() - 1);
      const dem::Intermittency in = dem::flow_intermittency(
          run.exit_times, t0, run.duration, kFlowBin, kPauseGaps * std::max(mean_gap, 1e-9));
      fano.push_back(in.fano_factor);
      fano_err.push_back(in.fano_factor_err);
      paused.push_back(in.paused_fraction);
      rate_sum += in.rate;
      continue;
    }
    std::vector<long> counts;
    bool started = false;
    for (const FlowBin& b : run.flow) {
      started = started || (b.discharged > 0 && b.t_start >= t_from - 1e-9);
      if (started && b.t_end <= run.duration + 1e-9) counts.push_back(b.discharged);
    }
    const auto n = static_cast<double>(counts.size());
    if (counts.size() < 3) {
      fano.push_back(kNaN);
      fano_err.push_back(kNaN);
      paused.push_back(kNaN);
      continue;
    }
    double sum = 0.0, sum_sq = 0.0, empty = 0.0;
    for (long c : counts) {
      sum += static_cast<double>(c);
      sum_sq += static_cast<double>(c) * static_cast<double>(c);
      if (c == 0) empty += 1.0;
    }
    const double mean = sum / n, var = (sum_sq - n * mean * mean) / (n - 1.0);
    rate_sum += mean / kFlowBin;
    fano.push_back(mean > 0.0 ? var / mean : kNaN);
    fano_err.push_back(mean > 0.0 ? var / mean * std::sqrt(2.0 / (n - 1.0)) : kNaN);
    paused.push_back(empty / n);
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
  return f;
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

OrificeEvidence analyse_runs(double orifice, std::span<const RunData> runs) {
  if (runs.empty()) throw InvalidParameter("analyse_runs", "runs", 0.0, "need at least one run");
  OrificeEvidence ev;
  ev.orifice = orifice;
  ev.runs = static_cast<int>(runs.size());
  ev.duration = std::numeric_limits<double>::infinity();
  for (const RunData& r : runs) ev.duration = std::min(ev.duration, r.duration);

  // Stationary time per run, and the start of the stationary regime (every run stationary).
  std::vector<stats::TrackSet> raw;
  for (const RunData& r : runs) raw.push_back(r.tracks);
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
  {
    double mean = 0.0;
    for (double t : ev.t_stat_runs) mean += t;
    mean /= static_cast<double>(ev.t_stat_runs.size());
    ev.t_stat = combine(mean, kVelocityBin / std::sqrt(12.0), ev.t_stat_runs);
  }
  if (!ev.t_stat_resolved) {
    ev.notes.push_back(
        "a run did not reach a stationary flow before T/2 = " + format_number(ev.duration / 2) +
        " tau; its 'stationary' analyses use the second half");
    t_from = std::min(t_from, ev.duration / 2);
  }

  // Velocity field: per window (fig. 1) and the stationary average (claim 6).
  std::vector<std::vector<FieldCell>> fields;
  for (const RunData& r : runs) fields.push_back(r.field);
  {
    long windows = 0;
    for (const auto& f : fields) {
      for (const FieldCell& c : f) windows = std::max(windows, c.window + 1);
    }
    for (long w = 0; w < windows; ++w) {
      std::vector<std::vector<FieldCell>> per_run;
      FieldWindow fw;
      for (const auto& f : fields) {
        std::vector<FieldCell> cells;
        for (const FieldCell& c : f) {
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
  }
  ev.stationary_field = average_field(fields, t_from);
  double x_max = 0.0;
  for (const AveragedCell& c : ev.stationary_field) x_max = std::max(x_max, std::abs(c.x));
  x_max -= kFlowCell / 2;  // leave out the cells against the rough walls
  double y_low = std::numeric_limits<double>::infinity(), y_high = -y_low;
  for (const stats::Track& t : runs[0].tracks.tracks) {
    for (double y : t.y) {
      y_low = std::min(y_low, y);
      y_high = std::max(y_high, y);
    }
  }
  ev.profile = fit_velocity_profile(ev.stationary_field, y_low, y_high, x_max);
  {
    std::vector<double> per_run;
    for (const auto& f : fields) {
      const std::vector<FieldCell>* one = &f;
      const VelocityProfileFit p = fit_velocity_profile(
          average_field(std::span<const std::vector<FieldCell>>(one, 1), t_from), y_low, y_high,
          x_max);
      per_run.push_back(p.ok ? p.B : kNaN);
    }
    if (ev.profile.ok) ev.B = combine(ev.profile.B, ev.profile.B_err, per_run);
  }

  // Stationary tracks, stride, local-flow removal.
  const long k_stat = std::lround(t_from / raw[0].frame_dt);
  std::vector<stats::TrackSet> stat_raw;
  for (const stats::TrackSet& r : raw) {
    stat_raw.push_back(frame_range(r, k_stat, r.n_frames - 1));
  }
  try {
    ev.stationary_speed = speed_of(pool_runs(stat_raw));
  } catch (const std::exception& e) {
    ev.notes.push_back(std::string("no stationary steps: ") + e.what());
  }
  {
    const double per_frame = ev.stationary_speed * raw[0].frame_dt;
    const long max_stride = std::max(1L, (raw[0].n_frames - k_stat) / kMinStationaryFrames);
    ev.stride = per_frame > 0.0
                    ? std::clamp(std::lround(kStepDisplacement / per_frame), 1L, max_stride)
                    : max_stride;
    ev.frame_dt = raw[0].frame_dt * static_cast<double>(ev.stride);
  }
  std::vector<stats::TrackSet> stat_removed;
  try {
    for (const stats::TrackSet& r : stat_raw) {
      stat_removed.push_back(remove_flow(every_nth_frame(r, ev.stride)));
    }
    const stats::TrackSet pooled = pool_runs(stat_removed);
    StationaryOne all = stationary_of(pooled, ev.stationary_speed);
    std::vector<StationaryOne> each;
    for (std::size_t i = 0; i < stat_removed.size(); ++i) {
      try {
        each.push_back(stationary_of(stat_removed[i], speed_of(stat_raw[i])));
      } catch (const std::exception&) {
      }
    }
    StationaryMsd& s = ev.stationary;
    for (int a = 0; a < 2; ++a) {
      s.curve[a] = all.curve[a];
      s.slope[a] = all.slope[a];
      s.crossover[a] = all.cross[a];
      s.time_crossover[a] = all.tcross[a];
      std::vector<double> gs, gl, cd, ct, ms;
      for (const StationaryOne& o : each) {
        gs.push_back(o.cross[a].gamma_short);
        gl.push_back(o.cross[a].gamma_long);
        cd.push_back(o.cross[a].tau_crossover);
        ct.push_back(o.tcross[a].tau_crossover);
        ms.push_back(o.min_slope[a]);
      }
      s.gamma_short[a] = combine(all.cross[a].gamma_short, kNaN, gs);
      s.gamma_long[a] = combine(all.cross[a].gamma_long, kNaN, gl);
      s.crossover_displacement[a] = combine(all.cross[a].tau_crossover, kNaN, cd);
      s.crossover_time[a] = combine(all.tcross[a].tau_crossover, kNaN, ct);
      s.min_slope[a] = combine(all.min_slope[a], kNaN, ms);
    }
    s.ok = true;
  } catch (const std::exception& e) {
    ev.stationary.message = e.what();
  }

  // Stationary PDFs over short and long windows.
  if (!stat_removed.empty() && ev.stationary_speed > 0.0) {
    const stats::TrackSet pooled = pool_runs(stat_removed);
    const long span = pooled.n_frames;
    for (int which = 0; which < 2; ++which) {
      const double target = which == 0 ? kShortDisplacement : kLongDisplacement;
      const long lag = std::max(1L, std::lround(target / (ev.stationary_speed * ev.frame_dt)));
      for (stats::Axis axis : stats::kAxes) {
        PdfEvidence& e =
            which == 0 ? ev.short_pdf[static_cast<int>(axis)] : ev.long_pdf[static_cast<int>(axis)];
        if (lag > span / 4) {
          e.lag_time = ev.frame_dt * static_cast<double>(lag);
          e.mean_displacement = target;
          e.message = "the window of mean displacement " + format_number(target) + " d needs " +
                      format_number(e.lag_time) +
                      " tau, more than a quarter of the stationary span";
          continue;
        }
        e = pdf_evidence(pooled, stat_removed, axis, lag, false, ev.stationary_speed);
      }
    }
  }

  // Early regime: from the opening until the mean vertical displacement reaches 2 d.
  try {
    std::vector<stats::TrackSet> early_raw;
    for (const stats::TrackSet& r : raw) early_raw.push_back(every_nth_frame(r, ev.stride));
    const stats::TrackSet pooled_raw = pool_runs(early_raw);
    stats::MsdOptions aging;
    aging.kind = stats::MsdKind::kAging;
    aging.reference_frame = 0;
    const stats::MsdCurve mean_curve = stats::compute_msd(pooled_raw, stats::Axis::kY, aging);
    EarlyMsd& early = ev.early;
    long k_end = 0;
    for (std::size_t i = 0; i < mean_curve.lags.size(); ++i) {
      // Only lags that keep at least half of the grains tracked from the opening.
      if (mean_curve.pairs[i] < 0.5 * mean_curve.pairs.front()) break;
      k_end = mean_curve.lags[i];
      if (std::abs(mean_curve.mean_displacement[i]) >= kEarlyDisplacement) {
        early.reached = true;
        break;
      }
    }
    if (k_end < 4)
      throw InvalidParameter("early regime", "frames", static_cast<double>(k_end),
                             "need at least 4 frames from the opening");
    const auto i_end = static_cast<std::size_t>(k_end - 1);
    early.lag_end = k_end;
    early.t_end = mean_curve.tau[i_end];
    early.mean_displacement_end = std::abs(mean_curve.mean_displacement[i_end]);
    if (!early.reached) {
      ev.notes.push_back("the early window ends at t = " + format_number(early.t_end) +
                         " tau with a mean displacement of " +
                         format_number(early.mean_displacement_end) + " d < 2 d");
    }
    long k_lo = 1;
    for (std::size_t i = 0; i < i_end; ++i) {
      if (std::abs(mean_curve.mean_displacement[i]) >= kEarlyFitStart) break;
      k_lo = mean_curve.lags[i] + 1;
    }
    k_lo = std::min(k_lo, k_end / 4);
    std::vector<stats::TrackSet> early_removed;
    for (const stats::TrackSet& r : early_raw) {
      early_removed.push_back(remove_flow(frame_range(r, 0, k_end)));
    }
    const stats::TrackSet pooled = pool_runs(early_removed);
    stats::ExponentOptions options;
    options.lags = log_lags(std::max(1L, k_lo), k_end, kExponentLags);
    aging.max_lag = k_end;
    const double early_speed = early.mean_displacement_end / early.t_end;
    for (stats::Axis axis : stats::kAxes) {
      const int a = static_cast<int>(axis);
      const stats::MsdCurve curve = stats::compute_msd(pooled, axis, aging);
      early.curve[a] = pick(curve, log_lags(1, k_end, kMsdPoints), early_speed);
      early.fit[a] = stats::fit_exponent(pooled, axis, aging, options);
      std::vector<double> per_run;
      for (const stats::TrackSet& r : early_removed) {
        try {
          per_run.push_back(stats::fit_exponent(r, axis, aging, options).gamma);
        } catch (const std::exception&) {
          per_run.push_back(kNaN);
        }
      }
      early.gamma[a] = combine(early.fit[a].gamma, early.fit[a].gamma_err, per_run);
    }
    if (!early.curve[0].msd.empty() && !early.curve[1].msd.empty()) {
      early.msd_ratio_z_over_x = early.curve[1].msd.back() / early.curve[0].msd.back();
    }
    early.ok = true;
    for (stats::Axis axis : stats::kAxes) {
      ev.early_pdf[static_cast<int>(axis)] =
          pdf_evidence(pooled, early_removed, axis, k_end, true, early_speed);
    }
  } catch (const std::exception& e) {
    ev.early.message = e.what();
  }

  ev.flow = flow_evidence(runs, t_from);

  return ev;
}

OrificeEvidence analyse_orifice(double orifice, std::span<const std::filesystem::path> run_dirs) {
  std::vector<RunData> runs;
  for (const auto& dir : run_dirs) runs.push_back(read_run(dir));
  return analyse_runs(orifice, runs);
}

}  // namespace anomdiff::validation
