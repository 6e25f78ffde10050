// `anomdiff fit FILE`: the MSD exponent gamma, the entropic index q of the displacement PDF and
// the test of gamma = 2/(3 - q), from a trajectory file (stats/fit_analysis.hpp does the work).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>

#include "cli/atomic_output.hpp"
#include "cli/commands.hpp"
#include "cli/fit_report.hpp"
#include "cli/huge_page_heap.hpp"
#include "cli/option_checks.hpp"
#include "cli/provenance.hpp"
#include "cli/trajectory_options.hpp"
#include "core/errors.hpp"
#include "core/gnuplot_runner.hpp"
#include "nlde/qgaussian.hpp"
#include "stats/fit_analysis.hpp"

namespace anomdiff::cli {

namespace {

void print_table(const FitArgs& args, const stats::FitAnalysis& a) {
  std::printf("anomdiff fit: %s (%s): %ld tracks of %ld particles, %ld frames, frame dt = %.6g\n",
              args.file.c_str(), stats::format_name(a.read.format), a.tracks, a.read.particles,
              a.frames, a.frame_dt);
  const stats::AxisAnalysis& r0 = a.axes.front();
  std::printf("MSD kind: %s", stats::msd_kind_name(r0.msd.kind));
  if (r0.msd.kind == stats::MsdKind::kAging)
    std::printf(" from t_ref = %.6g (frame %ld)", a.t_ref, a.reference_frame);
  if (args.local_flow > 0) {
    std::printf("; local mean flow removed (%ld cells of %.6g)\n", a.flow_cells, args.local_flow);
  } else if (!args.no_drift) {
    std::printf("; mean drift removed (vx = %.4g, vy = %.4g)\n", a.drift.vx, a.drift.vy);
  } else {
    std::printf("; no drift removal\n");
  }
  std::printf(
      "gamma over lags %ld..%ld frames (tau %.4g..%.4g) from the %ld of %ld tracks that cover "
      "every one; q from %ld displacements at lag %ld\n",
      r0.exponent.lags.front(), r0.exponent.lags.back(), r0.exponent.tau_min, r0.exponent.tau_max,
      r0.exponent.tracks_used, a.tracks, r0.displacement_count, a.displacement_lag);
  std::printf("errors: %s", r0.error_method.c_str());
  if (args.bootstrap > 0) {
    std::printf(" (%d resamples of tracks for q, %d of %ld tracks for gamma; seed %llu)",
                args.bootstrap, r0.bootstrap.gamma_resamples, r0.bootstrap.gamma_subsample,
                static_cast<unsigned long long>(args.seed));
  }
  std::printf("\n");
  std::printf("%-4s %8s %7s %19s %8s %7s %8s %7s %7s  %s\n", "axis", "gamma", "err",
              (std::to_string(static_cast<int>(std::lround(args.level * 100))) + "% CI").c_str(),
              "q", "err", "2/(3-q)", "err", "z", "gamma = 2/(3-q)");
  for (const stats::AxisAnalysis& r : a.axes) {
    char z[16] = "      -";  // no z without a verdict
    if (r.link.verdict != stats::LinkVerdict::kUndetermined) {
      std::snprintf(z, sizeof z, "%7.2f", r.link.z_score);
    }
    std::printf("%-4s %8.4f %7.4f [%8.4f, %8.4f] %8.4f %7.4f %8.4f %7.4f %s  %s\n",
                stats::axis_name(r.axis), r.exponent.gamma, r.gamma_err, r.gamma_ci_low,
                r.gamma_ci_high, r.q_fit.q, r.q_err, r.link.gamma_predicted,
                r.link.gamma_predicted_err, z, stats::link_verdict_name(r.link.verdict));
  }
  for (const stats::AxisAnalysis& r : a.axes) {
    std::printf("  %s: KS p = %.3g, AD p = %.3g, LR vs Gaussian p = %.3g, histogram LSQ q = %.4f",
                stats::axis_name(r.axis), r.q_fit.ks.p_value, r.q_fit.ad.p_value,
                r.q_fit.lr_p_value, r.histogram_fit.q);
    if (r.crossover) {
      std::printf(", two regimes %.3f -> %.3f at tau = %.4g", r.crossover->gamma_short,
                  r.crossover->gamma_long, r.crossover->tau_crossover);
    }
    std::printf("\n");
    if (!r.link.note.empty())
      std::printf("  %s: note: %s\n", stats::axis_name(r.axis), r.link.note.c_str());
    if (r.link.verdict == stats::LinkVerdict::kUndetermined) {
      std::printf("  %s: no verdict: %s\n", stats::axis_name(r.axis),
                  r.link.undetermined_reason.c_str());
    }
  }
}

// Log axes are labelled 10^n (enhanced text: the exponent a superscript), and set back to
// gnuplot's default "% h" for the next figure's linear axes.
constexpr const char* kDecadesXY = "set format x \"10^{%L}\"\nset format y \"10^{%L}\"\n";
constexpr const char* kDecadesY = "set format y \"10^{%L}\"\n";
constexpr const char* kPlainFormats = "set format x \"% h\"\nset format y \"% h\"\n";

// The data files of one axis (msd_, fitted_msd_, slope_, pdf_, pdf_fit_ AXIS.dat). The fitted
// curves are tabulated here (nlde::pdf), not re-typed as gnuplot formulas.
void add_axis_data(core::GnuplotJob& job,
                   const stats::FitAnalysis& a,
                   const stats::AxisAnalysis& r) {
  const std::string ax = stats::axis_name(r.axis);
  const stats::ExponentFit& e = r.exponent;
  auto text = [] {
    std::ostringstream f;
    f.precision(17);
    return f;
  };
  std::ostringstream d = text(), f = text(), s = text(), p = text(), c = text();
  // Every track present at each lag (their number in column 3); the fit's own data, the
  // tracks that cover every fitted lag, go to fitted_msd_*.dat with the power law.
  d << "# tau msd tracks_or_pairs mean_flow_displacement\n";
  for (std::size_t i = 0; i < r.msd.tau.size(); ++i) {
    d << r.msd.tau[i] << ' ' << r.msd.msd[i] << ' ' << r.msd.pairs[i] << ' '
      << (i < r.mean_flow_displacement.size() ? r.mean_flow_displacement[i] : 0.0) << '\n';
  }
  f << "# tau fitted_msd(" << e.tracks_used << " tracks) power_law\n";
  for (std::size_t j = 0; j < e.lags.size(); ++j) {
    const double t = static_cast<double>(e.lags[j]) * a.frame_dt;
    f << t << ' ' << r.fitted_msd[j] << ' ' << e.prefactor * std::pow(t, e.gamma) << '\n';
  }
  for (std::size_t i = 0; i < r.slope.tau.size(); ++i) {
    s << r.slope.tau[i] << ' ' << r.slope.slope[i] << '\n';
  }
  p << "# u density density_err\n";
  for (std::size_t i = 0; i < r.linear_pdf.centre.size(); ++i) {
    if (r.linear_pdf.counts[i] > 0) {
      p << r.linear_pdf.centre[i] << ' ' << r.linear_pdf.density[i] << ' '
        << r.linear_pdf.density_err[i] << '\n';
    }
  }
  c << "# u qgaussian gaussian(unit variance)\n";
  const nlde::QGaussian g(r.q_fit.q, r.q_fit.location, r.q_fit.scale);
  const nlde::QGaussian normal(1.0, 0.0, std::sqrt(2.0));
  const double lo = r.linear_pdf.edges.front(), hi = r.linear_pdf.edges.back();
  constexpr int kPoints = 400;
  for (int i = 0; i <= kPoints; ++i) {
    const double u = lo + (hi - lo) * i / kPoints;
    c << u << ' ' << nlde::pdf(g, u) << ' ' << nlde::pdf(normal, u) << '\n';
  }
  job.data.emplace_back("msd_" + ax + ".dat", d.str());
  job.data.emplace_back("fitted_msd_" + ax + ".dat", f.str());
  job.data.emplace_back("slope_" + ax + ".dat", s.str());
  job.data.emplace_back("pdf_" + ax + ".dat", p.str());
  job.data.emplace_back("pdf_fit_" + ax + ".dat", c.str());
}

// The script's part for one axis: msd_AXIS.png (log-log, the local slope on y2) and
// pdf_AXIS.png (semi-log).
std::string axis_script(const stats::FitAnalysis& a, const stats::AxisAnalysis& r) {
  const std::string ax = stats::axis_name(r.axis);
  const stats::ExponentFit& e = r.exponent;
  std::ostringstream script;
  script.precision(17);
  script << "set output 'msd_" << ax << ".png'\nset logscale xy\n"
         << kDecadesXY << "set xlabel 'tau'\n"
         << "set ylabel '" << stats::msd_kind_name(r.msd.kind) << " MSD (" << ax << ")'\n"
         << "set y2label 'local slope d log MSD / d log tau'\nset y2tics\nset y2range [0:3]\n"
         << "set key top left\n"
         << "plot 'msd_" << ax
         << ".dat' u 1:2 w p pt 7 ps 0.6 t 'MSD (all tracks at each lag)', 'fitted_msd_" << ax
         << ".dat' u 1:2 w p pt 6 ps 1.2 t 'fitted MSD (" << e.tracks_used
         << " tracks covering every lag)', '' u 1:3 w l lw 2 t sprintf('gamma = %.3f', " << e.gamma
         << "), 'slope_" << ax << ".dat' u 1:2 axes x1y2 w lp pt 5 ps 0.5 t 'local slope'\n"
         << "unset y2tics\nunset y2label\nunset logscale\n"
         << kPlainFormats;
  script << "set output 'pdf_" << ax << ".png'\nset logscale y\n"
         << kDecadesY << "set xlabel 'displacement / sd'\n"
         << "set ylabel 'PDF (" << ax << ", lag " << a.displacement_lag
         << " frames)'\nset key top right\n"
         << "plot 'pdf_" << ax << ".dat' u 1:2:3 w yerrorbars pt 7 ps 0.6 t 'data', 'pdf_fit_" << ax
         << ".dat' u 1:2 w l lw 2 t sprintf('q-Gaussian q = %.3f', " << r.q_fit.q
         << "), '' u 1:3 w l dt 2 t 'Gaussian'\n"
         << "unset logscale\n"
         << kPlainFormats;
  return script.str();
}

// Renders the plots through the shared runner (core/gnuplot_runner.hpp) in a private folder;
// only then do the PNGs, their data and plots.gp appear in DIR, each whole. When gnuplot is
// missing or fails, DIR gets the data and plots.gp (exit 4, the message says so); when writing
// the data fails (a full disk), DIR is not created (issue 14, item 3).
void write_plots(const std::string& dir, const stats::FitAnalysis& a) try {
  core::GnuplotJob job;
  job.script_name = "plots.gp";
  job.script = "set terminal pngcairo enhanced size 900,650\nset grid\n";
  for (const stats::AxisAnalysis& r : a.axes) {
    add_axis_data(job, a, r);
    job.script += axis_script(a, r);
    for (const char* kind : {"msd_", "pdf_"}) {
      job.outputs.push_back(kind + std::string(stats::axis_name(r.axis)) + ".png");
    }
  }
  const core::GnuplotResult result = core::render_gnuplot(dir, job);
  if (!result.ok) throw std::ios_base::failure("not drawn: " + result.error);
} catch (const std::exception& e) {
  // Say which folder: the runner names the file that failed, not the option. libstdc++'s
  // ": iostream error" (no system reason) is dropped here, where it would end up inside.
  std::string what = e.what();
  constexpr std::string_view kSuffix = ": iostream error";
  if (what.ends_with(kSuffix)) what.resize(what.size() - kSuffix.size());
  throw std::ios_base::failure("--plots " + dir + ": " + what);
}

void run_fit(const FitArgs& args) {
  stats::FitOptions settings = fit_settings(args);
  // Progress for big files and long bootstraps, on a terminal only: a pipe or a log gets the
  // results and the one-line errors alone.
  if (!args.quiet && ::isatty(STDERR_FILENO)) {
    std::fprintf(stderr, "fit: reading %s\n", args.file.c_str());
    settings.progress = [](const std::string& stage) {
      std::fprintf(stderr, "fit: %s\n", stage.c_str());
    };
  }
  // The samples go into fresh memory: about 16 bytes a sample, under a text file's size
  // (17-digit coordinates take ~37 bytes a sample), plus the analysis's arrays. Not for a file
  // read once per axis (stats::reads_once_per_axis), whose point is its memory: the second
  // read's arrays did not all land in the first one's freed huge pages (10^8 samples: peak
  // 1049 MiB with, 809 MiB without).
  std::error_code size_error;
  const std::uintmax_t size = std::filesystem::file_size(args.file, size_error);
  if (!size_error && !stats::reads_once_per_axis(args.file, settings)) {
    prepare_huge_page_heap(static_cast<std::size_t>(size) + (std::size_t{32} << 20));
  }
  stats::FitAnalysis a = stats::analyse_trajectories(args.file, settings);
  name_flags(a);
  for (const std::string& w : a.read.warnings) std::cerr << "anomdiff: warning: " << w << '\n';
  print_table(args, a);
  if (!args.json_path.empty()) {
    AtomicOutput out(args.json_path);
    nlohmann::json j = fit_json(args, a);
    j["provenance"] = provenance(kFitUnits);
    out.stream() << j.dump(2) << '\n';
    out.commit();
  }
  if (!args.plots_dir.empty()) write_plots(args.plots_dir, a);
}

}  // namespace

void add_fit_command(CLI::App& app) {
  auto args = std::make_shared<FitArgs>();
  CLI::App* cmd = app.add_subcommand("fit",
                                     "MSD exponent gamma, q of the displacement PDF, and the test "
                                     "of gamma = 2/(3-q), from trajectories");
  add_trajectory_options(*cmd, *args);
  cmd->add_option("--msd", args->msd, "MSD kind: aging or time-averaged")->capture_default_str();
  cmd->add_option("--lags", args->lags,
                  "fit lags in frames: A:B (12 log-spaced) or 1,2,4,8 (default: automatic)");
  cmd->add_option("--lag", args->lag,
                  "displacement lag (frames) of the fitted PDF (default: middle of the fit lags)")
      ->check(integer_in(1, std::numeric_limits<long>::max()));
  cmd->add_option("--json", args->json_path, "write every result and setting as JSON to this file");
  cmd->add_option("--plots", args->plots_dir,
                  "write gnuplot PNGs (MSD, local slope, PDFs) into this folder");
  cmd->add_option("--bootstrap", args->bootstrap,
                  "track resamples for the errors of gamma and q and their correlation (0: the "
                  "sandwich and the observed information)")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed of the bootstrap")->capture_default_str();
  cmd->add_option(
         "--local-flow", args->local_flow,
         "subtract the local mean flow on square cells of this side instead of the global drift")
      ->check(finite_positive());
  cmd->add_option("--level", args->level,
                  "confidence level of the gamma interval and the link verdict")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "no progress lines on stderr (shown on a terminal)");
  cmd->callback([args] { run_fit(*args); });
}

}  // namespace anomdiff::cli
