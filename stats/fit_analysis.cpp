#include "stats/fit_analysis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <span>
#include <system_error>
#include <thread>
#include <utility>

#include "core/errors.hpp"
#include "core/thread_count.hpp"
#include "stats/input_error.hpp"
#include "stats/log_lags.hpp"
#include "stats/number_parsing.hpp"

namespace anomdiff::stats {

std::vector<long> parse_lags(std::string_view text) {
  const std::string shown(text);
  auto bad = [&](const char* why) {
    return std::invalid_argument("FitOptions.lags '" + shown + "': " + why +
                                 " (expected A:B or a list 1,2,4,8 of frames)");
  };
  std::vector<long> lags;
  const std::size_t colon = text.find(':');
  if (colon != std::string_view::npos) {
    const auto a = parse_integer(trim(text.substr(0, colon)));
    const auto b = parse_integer(trim(text.substr(colon + 1)));
    if (!a || !b) throw bad("bounds must be integers");
    if (*a < 1 || *b <= *a) throw bad("need 1 <= A < B");
    constexpr int kCount = 12;
    return log_spaced_lags(*a, *b, kCount);
  }
  std::vector<std::string_view> fields;
  split_fields(text, ',', fields);
  for (std::string_view f : fields) {
    const auto v = parse_integer(f);
    if (!v || *v < 1) throw bad("every lag must be an integer >= 1");
    lags.push_back(*v);
  }
  std::sort(lags.begin(), lags.end());
  lags.erase(std::unique(lags.begin(), lags.end()), lags.end());
  if (lags.size() < 2) throw bad("need at least two distinct lags");
  return lags;
}

namespace {

// |<dr>|(tau) from the components' mean displacements (before drift removal).
std::vector<double> flow_distance(const MsdCurve& x, const MsdCurve& y) {
  std::vector<double> d(std::min(x.mean_displacement.size(), y.mean_displacement.size()));
  for (std::size_t i = 0; i < d.size(); ++i)
    d[i] = std::hypot(x.mean_displacement[i], y.mean_displacement[i]);
  return d;
}

// The errors of gamma and q the link is judged with (stats/track_bootstrap.hpp), and the
// reasons for no verdict that the data give.
void assign_errors(AxisAnalysis& r,
                   const TrackSet& tracks,
                   const MsdOptions& msd,
                   const Eigen::MatrixXd& rows,
                   std::span<const double> d,
                   long displacement_lag,
                   const FitOptions& s) {
  r.gamma_err = r.exponent.gamma_err;
  r.gamma_ci_low = r.exponent.ci_low;
  r.gamma_ci_high = r.exponent.ci_high;
  r.q_err = r.q_fit.q_err;
  r.error_method = "sandwich (gamma), observed information (q)";
  double correlation = 0.0;
  if (s.bootstrap > 0) {
    TrackBootstrapInput in;
    in.tracks = &tracks;
    in.axis = r.axis;
    in.msd = msd;
    in.lags = r.exponent.lags;
    in.rows = &rows;
    in.displacement_lag = displacement_lag;
    in.displacements = d;
    in.gamma = r.exponent.gamma;
    in.q_start = Eigen::Vector3d(r.q_fit.q, r.q_fit.location, std::log(r.q_fit.scale));
    TrackBootstrapOptions o;
    o.q_resamples = s.bootstrap;
    o.gamma_resamples = s.gamma_resamples;
    o.seed = s.seed;
    o.level = s.level;
    o.threads = s.threads;
    r.bootstrap = bootstrap_tracks(in, o);
    r.error_method = "track bootstrap";
    r.gamma_err = r.gamma_ci_low = r.gamma_ci_high = std::numeric_limits<double>::infinity();
    if (r.bootstrap.gamma_valid) {
      r.gamma_err = r.bootstrap.gamma_err;
      r.gamma_ci_low = r.bootstrap.gamma_low;
      r.gamma_ci_high = r.bootstrap.gamma_high;
    }
    r.q_err = r.bootstrap.q_valid ? r.bootstrap.q_err : std::numeric_limits<double>::infinity();
    correlation = r.bootstrap.gamma_q_correlation;
  }
  const double q_err_for_link = std::isfinite(r.q_err) ? r.q_err : 0.0;
  const double gamma_err_for_link = std::isfinite(r.gamma_err) ? r.gamma_err : 0.0;
  r.link = test_q_gamma_link(r.exponent.gamma, gamma_err_for_link, r.q_fit.q, q_err_for_link,
                             s.level, correlation);
  if (s.bootstrap > 0 && !r.bootstrap.message.empty() &&
      (!r.bootstrap.gamma_valid || !r.bootstrap.q_valid)) {
    mark_undetermined(r.link, "track bootstrap: " + r.bootstrap.message);
  }
  if (s.bootstrap == 0 && msd.kind == MsdKind::kTimeAveraged) {
    mark_undetermined(
        r.link,
        "the time-averaged displacements overlap, and q's observed information "
        "counts each window as independent: use the track bootstrap (FitOptions.bootstrap)");
  }
  if (r.q_fit.status != FitStatus::kConverged)
    mark_undetermined(r.link, "q fit " + r.q_fit.message);
  if (!r.q_regular) {
    mark_undetermined(r.link,
                      "q <= 0: the maximum-likelihood q is not regular there (the support's edge "
                      "moves with the parameters), so its error is unreliable");
  }
}

}  // namespace

void validate(const FitOptions& s) {
  if (!(s.level > 0.0 && s.level < 1.0))
    throw InvalidParameter("fit", "level", s.level, "must be in (0, 1)");
  if (s.bootstrap < 0)
    throw InvalidParameter("fit", "FitOptions.bootstrap", s.bootstrap, "must be >= 0");
  if (s.local_flow_cell < 0.0)
    throw InvalidParameter("fit", "FitOptions.local_flow_cell", s.local_flow_cell, "must be >= 0");
}

namespace {

// The MSD of the settings' kind, from the aging reference frame --t-ref names.
MsdOptions msd_options(const TrackSet& tracks, const FitOptions& s) {
  MsdOptions msd;
  msd.kind = s.kind;
  msd.threads = s.threads;
  if (s.t_ref)
    msd.reference_frame = reference_frame_of(tracks, *s.t_ref, "fit", "FitOptions.t_ref");
  return msd;
}

double sample_sd(const std::vector<double>& d) {
  double mean = 0.0, ss = 0.0;
  for (double v : d) mean += v;
  mean /= static_cast<double>(d.size());
  for (double v : d) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(d.size() - 1));
}

// The q fit of the normalised displacements, their histograms and the histogram fit; `d` is
// normalised in its own storage (and left so).
void fit_displacement_pdf(AxisAnalysis& r, std::vector<double>& d, const FitOptions& s) {
  r.displacement_sd = sample_sd(d);
  d = normalise_by_sd(std::move(d));
  const std::vector<double>& u = d;
  QFitOptions qo;
  qo.threads = s.threads;
  r.q_fit = fit_qgaussian_ml(u, qo);
  double umax = 0.0;
  for (double v : u) umax = std::max(umax, std::abs(v));
  const double range = std::max(1.0, std::ceil(umax));
  constexpr int kLinearBins = 60;  // ~ the seed paper's resolution over +-6 sd
  constexpr int kLogBins = 30;
  r.linear_pdf = linear_histogram(u, kLinearBins, -range, range);
  r.log_pdf = log_histogram(u, kLogBins, 1e-2, range);
  r.histogram_fit = fit_qgaussian_histogram(r.linear_pdf);
  r.q_regular = r.q_fit.q > 0.0;
}

// One axis: MSD, gamma, local slope and crossover, the displacement PDF's q, their errors and
// the link. `d` holds the axis's displacements (its storage is the caller's, reused by the next
// axis).
AxisAnalysis analyse_axis(Axis axis,
                          const TrackSet& tracks,
                          const MsdOptions& msd,
                          const ExponentOptions& eo,
                          const FitAnalysis& a,
                          const FitOptions& s,
                          std::vector<double>& d) {
  auto progress = [&s](const std::string& stage) {
    if (s.progress) s.progress(stage);
  };
  AxisAnalysis r;
  r.axis = axis;
  progress(std::string("axis ") + axis_name(axis) + ": MSD and gamma");
  r.msd = compute_msd(tracks, axis, msd);
  Eigen::MatrixXd rows;  // the per-track MSDs gamma was fitted to, resampled below
  r.exponent = fit_exponent(tracks, axis, msd, eo, &rows);
  r.slope = local_slope(r.msd);
  if (r.msd.tau.size() >= 5) {
    bool positive =
        std::all_of(r.msd.msd.begin(), r.msd.msd.end(), [](double v) { return v > 0.0; });
    if (positive) r.crossover = fit_two_regimes(r.msd.tau, r.msd.msd);
  }
  displacements(tracks, axis, msd, a.displacement_lag, d);
  r.displacement_count = static_cast<long>(d.size());
  constexpr std::size_t kMinimumDisplacements = 10;  // the q fit's own minimum
  if (d.size() < kMinimumDisplacements) {
    throw InvalidParameter("fit", "FitOptions.displacement_lag",
                           static_cast<double>(a.displacement_lag),
                           "gives only " + std::to_string(d.size()) + " displacements on axis " +
                               axis_name(axis) + " (need >= 10)");
  }
  progress(std::string("axis ") + axis_name(axis) + ": q fit to " + std::to_string(d.size()) +
           " displacements" +
           (s.bootstrap > 0 ? ", then " + std::to_string(s.bootstrap) + " track resamples"
                            : std::string()));
  // d is normalised in place below; the track bootstrap resamples the raw displacements, which
  // are kept in a copy only when it runs.
  std::vector<double> raw;
  if (s.bootstrap > 0) raw = d;
  fit_displacement_pdf(r, d, s);
  r.fitted_msd.resize(static_cast<std::size_t>(rows.cols()));
  for (Eigen::Index j = 0; j < rows.cols(); ++j)
    r.fitted_msd[static_cast<std::size_t>(j)] = rows.col(j).mean();
  assign_errors(r, tracks, msd, rows, raw, a.displacement_lag, s);
  const std::vector<long>& lags = eo.lags;
  r.link.basis =
      std::string(msd_kind_name(s.kind)) + " MSD" +
      (s.kind == MsdKind::kAging ? " from t_ref = " + format_double(a.t_ref) : std::string()) +
      ", gamma fitted over lags " + std::to_string(lags.front()) + ".." +
      std::to_string(lags.back()) + " frames, q fitted to displacements at lag " +
      std::to_string(a.displacement_lag) + " frames";
  return r;
}

}  // namespace

namespace {

// What a fit says of its tracks before any axis: the set's shape and the reference frame.
FitAnalysis describe(const TrackSet& tracks, const MsdOptions& msd, const FitOptions& s) {
  if (s.progress) {
    s.progress(std::to_string(tracks.tracks.size()) + " tracks, " +
               std::to_string(tracks.sample_count()) + " samples, " +
               std::to_string(tracks.n_frames) + " frames read");
  }
  FitAnalysis a;
  a.source = tracks.source;
  a.tracks = static_cast<long>(tracks.tracks.size());
  a.frames = tracks.n_frames;
  a.t0 = tracks.t0;
  a.frame_dt = tracks.frame_dt;
  a.samples = tracks.sample_count();
  a.reference_frame = msd.reference_frame;
  a.t_ref = tracks.time_of_frame(msd.reference_frame);
  return a;
}

// The fitted lags and the PDF's displacement lag, from the tracks' extents alone.
ExponentOptions exponent_options(const TrackSet& tracks,
                                 const MsdOptions& msd,
                                 const FitOptions& s,
                                 FitAnalysis& a) {
  ExponentOptions eo;
  eo.level = s.level;
  eo.lags = s.lags.empty() ? automatic_lags(tracks, msd, eo.automatic_count) : s.lags;
  if (eo.lags.size() < 2) {
    throw InvalidParameter("fit", "fit lags", static_cast<double>(eo.lags.size()),
                           "the tracks are too short for an MSD fit (need >= 2 lags)");
  }
  a.displacement_lag =
      s.displacement_lag > 0
          ? s.displacement_lag
          : std::max(1L,
                     std::lround(std::sqrt(static_cast<double>(eo.lags.front() * eo.lags.back()))));
  return eo;
}

std::vector<AxisAnalysis> analyse_axes_in_turn(const TrackSet& tracks,
                                               const MsdOptions& msd,
                                               const ExponentOptions& eo,
                                               const FitAnalysis& a,
                                               const FitOptions& s) {
  std::vector<AxisAnalysis> axes;
  std::vector<double> displacement_storage;  // of one axis at a time, reused by the next
  for (Axis axis : kAxes)
    axes.push_back(analyse_axis(axis, tracks, msd, eo, a, s, displacement_storage));
  return axes;
}

// The axes side by side: with two threads or more and displacement pools small enough to hold
// both at once (each at most a sample per sample read: 8 bytes a sample). Aging pools hold one
// displacement per track.
bool side_by_side(const TrackSet& tracks, MsdKind kind, const FitOptions& s) {
  constexpr std::size_t kMaxPool = std::size_t{1} << 23;  // 64 MiB of displacements an axis
  return core::resolve_thread_count(s.threads) >= 2 &&
         (kind == MsdKind::kAging || tracks.sample_count() <= kMaxPool);
}

// x on the calling thread and y on another, each with its share of the threads: every result
// is independent of the thread count (each step reduces in a fixed order), so the axes are
// those of analyse_axes_in_turn. Progress lines are told one at a time; an error is the first
// axis's that failed, in axis order, as in turn.
std::vector<AxisAnalysis> analyse_axes_side_by_side(const TrackSet& tracks,
                                                    const MsdOptions& msd,
                                                    const ExponentOptions& eo,
                                                    const FitAnalysis& a,
                                                    const FitOptions& s) {
  const int threads = core::resolve_thread_count(s.threads);
  std::mutex progress_mutex;
  std::array<FitOptions, 2> settings{s, s};
  std::array<MsdOptions, 2> msds{msd, msd};
  for (std::size_t i = 0; i < 2; ++i) {
    settings[i].threads = msds[i].threads = i == 0 ? (threads + 1) / 2 : threads / 2;
    if (s.progress) {
      settings[i].progress = [&s, &progress_mutex](const std::string& stage) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        s.progress(stage);
      };
    }
  }
  std::vector<AxisAnalysis> axes(2);
  std::array<std::exception_ptr, 2> errors;
  auto run = [&](std::size_t i) {
    try {
      std::vector<double> displacement_storage;
      axes[i] = analyse_axis(kAxes[i], tracks, msds[i], eo, a, settings[i], displacement_storage);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  };
  std::thread y(run, 1);
  run(0);
  y.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  return axes;
}

}  // namespace

FitAnalysis analyse_tracks(TrackSet tracks, const FitOptions& s) {
  validate(s);
  const MsdOptions msd = msd_options(tracks, s);
  FitAnalysis a = describe(tracks, msd, s);
  // The fig. 4 axis needs the displacement with the flow in it: computed before removal (the
  // mean displacements alone, without the squares and their FFT).
  const std::vector<double> flow = flow_distance(mean_displacement(tracks, Axis::kX, msd),
                                                 mean_displacement(tracks, Axis::kY, msd));
  if (s.local_flow_cell > 0.0) {
    a.flow_cells = remove_local_flow(tracks, s.local_flow_cell);
  } else if (s.remove_drift) {
    a.drift = mean_velocity(tracks);
    remove_global_drift(tracks, a.drift);
  }
  const ExponentOptions eo = exponent_options(tracks, msd, s, a);
  a.axes = side_by_side(tracks, msd.kind, s) ? analyse_axes_side_by_side(tracks, msd, eo, a, s)
                                             : analyse_axes_in_turn(tracks, msd, eo, a, s);
  for (AxisAnalysis& r : a.axes) r.mean_flow_displacement = flow;
  return a;
}

namespace {

template <class Input>
FitAnalysis read_and_analyse(const FitOptions& settings, const Input& read_with) {
  ReadSummary summary;
  ReadOptions read = settings.read;
  if (read.threads == 0) read.threads = settings.threads;
  TrackSet tracks = read_with(read, &summary);
  FitAnalysis a = analyse_tracks(std::move(tracks), settings);
  a.read = summary;
  return a;
}

}  // namespace

bool reads_once_per_axis(const std::filesystem::path& file, const FitOptions& s) {
  if (s.local_flow_cell > 0.0 || std::isfinite(s.read.max_jump)) return false;
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) return false;  // a pipe reads once
  const std::uintmax_t size = std::filesystem::file_size(file, error);
  return !error && size >= s.one_axis_from_bytes;
}

namespace {

// The second read must find the tracks the first one did (the file unchanged in between).
void check_same_tracks(const FitAnalysis& a, const TrackSet& tracks, const ReadSummary& summary) {
  const bool same =
      static_cast<long>(tracks.tracks.size()) == a.tracks && tracks.n_frames == a.frames &&
      tracks.t0 == a.t0 && tracks.frame_dt == a.frame_dt && tracks.sample_count() == a.samples &&
      summary.samples_read == a.read.samples_read && summary.samples_kept == a.read.samples_kept &&
      summary.particles == a.read.particles;
  if (!same) {
    throw TrajectoryInputError(a.source, summary.lines,
                               "the file changed between its two reads (one per axis): read " +
                                   std::to_string(a.samples) + " samples, then " +
                                   std::to_string(tracks.sample_count()));
  }
}

// analyse_tracks, one coordinate in memory at a time: each axis reads the file anew keeping
// its coordinate only. Every step of analyse_tracks is per axis (the drift's components, the
// mean displacements, the fit), or depends on the tracks' extents alone (the lags), so the
// results are those of one read of both.
FitAnalysis analyse_one_axis_at_a_time(const std::filesystem::path& file, const FitOptions& s) {
  validate(s);
  FitAnalysis a;
  std::vector<MsdCurve> mean_displacements;
  for (Axis axis : kAxes) {
    ReadOptions read = s.read;
    if (read.threads == 0) read.threads = s.threads;
    read.one_axis = axis;
    ReadSummary summary;
    TrackSet tracks = read_trajectories(file, read, &summary);
    const MsdOptions msd = msd_options(tracks, s);
    if (axis == Axis::kX) {
      a = describe(tracks, msd, s);
      a.read = summary;
      a.read_passes = 2;
    } else {
      check_same_tracks(a, tracks, summary);
    }
    if (s.progress && axis == Axis::kX) {
      s.progress("reading one coordinate at a time (a file of at least " +
                 std::to_string(s.one_axis_from_bytes) + " bytes): y read next");
    }
    mean_displacements.push_back(mean_displacement(tracks, axis, msd));
    if (s.remove_drift) {
      const Velocity v = mean_velocity(tracks);  // the other component is 0: not read
      if (axis == Axis::kX) {
        a.drift.vx = v.vx;
      } else {
        a.drift.vy = v.vy;
      }
      remove_global_drift(tracks, v);
    }
    const ExponentOptions eo = exponent_options(tracks, msd, s, a);
    std::vector<double> displacement_storage;
    a.axes.push_back(analyse_axis(axis, tracks, msd, eo, a, s, displacement_storage));
  }
  const std::vector<double> flow = flow_distance(mean_displacements[0], mean_displacements[1]);
  for (AxisAnalysis& r : a.axes) r.mean_flow_displacement = flow;
  return a;
}

}  // namespace

FitAnalysis analyse_trajectories(const std::filesystem::path& file, const FitOptions& settings) {
  if (reads_once_per_axis(file, settings)) return analyse_one_axis_at_a_time(file, settings);
  return read_and_analyse(settings, [&](const ReadOptions& read, ReadSummary* summary) {
    return read_trajectories(file, read, summary);
  });
}

FitAnalysis analyse_trajectories(std::istream& in,
                                 const std::string& source,
                                 const FitOptions& settings) {
  return read_and_analyse(settings, [&](const ReadOptions& read, ReadSummary* summary) {
    return read_trajectories(in, source, read, summary);
  });
}

}  // namespace anomdiff::stats
