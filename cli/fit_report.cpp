#include "cli/fit_report.hpp"

#include <cmath>
#include <stdexcept>

#include "cli/field_flags.hpp"
#include "core/errors.hpp"

namespace anomdiff::cli {

namespace {

nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

stats::FitOptions fit_settings(const FitArgs& a) {
  stats::FitOptions s;
  s.read.format = stats::parse_format_name(a.format);
  s.read.dt = a.dt;
  if (a.fps) {
    if (!(*a.fps > 0.0) || !std::isfinite(*a.fps)) {
      throw InvalidParameter("fit", "--fps", *a.fps, "must be finite and > 0");
    }
    s.read.dt = 1.0 / *a.fps;
  }
  s.read.length_scale = a.mpp;
  if (!a.window.empty()) s.read.window = stats::parse_window(a.window);
  s.read.max_jump = a.max_jump;
  s.read.strict = a.strict;
  if (a.msd == "aging") {
    s.kind = stats::MsdKind::kAging;
  } else if (a.msd == "time-averaged") {
    s.kind = stats::MsdKind::kTimeAveraged;
  } else {
    throw std::invalid_argument("--msd '" + a.msd + "' is not one of aging, time-averaged");
  }
  s.t_ref = a.t_ref;
  if (!a.lags.empty()) s.lags = stats::parse_lags(a.lags);
  if (a.lag < 0) throw InvalidParameter("fit", "--lag", static_cast<double>(a.lag), "must be >= 1");
  s.displacement_lag = a.lag;
  s.bootstrap = a.bootstrap;
  s.seed = a.seed;
  s.remove_drift = !a.no_drift;
  s.local_flow_cell = a.local_flow;
  s.level = a.level;
  s.threads = a.threads;
  return s;
}

namespace {

nlohmann::json histogram_json(const stats::Histogram& h) {
  return {{"logarithmic", h.logarithmic},
          {"edges", h.edges},
          {"centre", h.centre},
          {"counts", h.counts},
          {"density", h.density},
          {"density_err", h.density_err},
          {"total", h.total}};
}

}  // namespace

void name_flags(stats::FitAnalysis& a) {
  for (std::string& w : a.read.warnings) w = with_flag_names(w);
  for (stats::AxisAnalysis& r : a.axes) {
    r.link.note = with_flag_names(r.link.note);
    r.link.undetermined_reason = with_flag_names(r.link.undetermined_reason);
  }
}

nlohmann::json fit_json(const FitArgs& args, const stats::FitAnalysis& a) {
  nlohmann::json j;
  j["inputs"] = {{"file", args.file},
                 {"format", stats::format_name(a.read.format)},
                 {"lines", a.read.lines},
                 {"samples_read", a.read.samples_read},
                 {"samples_kept", a.read.samples_kept},
                 {"particles", a.read.particles},
                 {"tracks", a.tracks},
                 {"splits_at_gaps", a.read.splits_at_gaps},
                 {"splits_at_jumps", a.read.splits_at_jumps},
                 {"dropped_short_tracks", a.read.dropped_short_tracks},
                 {"frames", a.frames},
                 {"t0", a.t0},
                 {"frame_dt", a.frame_dt},
                 {"read_passes", a.read_passes},
                 {"warnings", a.read.warnings}};
  j["settings"] = {
      {"format", args.format},
      {"dt", args.fps ? 1.0 / *args.fps : args.dt},
      {"fps", args.fps ? nlohmann::json(*args.fps) : nlohmann::json(nullptr)},
      {"mpp", args.mpp},
      {"window", args.window.empty() ? nlohmann::json(nullptr) : nlohmann::json(args.window)},
      {"t_ref", a.t_ref},
      {"reference_frame", a.reference_frame},
      {"msd", args.msd},
      {"lags", args.lags.empty() ? nlohmann::json("automatic") : nlohmann::json(args.lags)},
      {"lag", a.displacement_lag},
      {"bootstrap", args.bootstrap},
      {"seed", args.seed},
      {"max_jump", number(args.max_jump)},
      {"strict", args.strict},
      {"drift_removal", args.local_flow > 0 ? "local" : (args.no_drift ? "none" : "global")},
      {"local_flow_cell", args.local_flow},
      {"level", args.level},
      {"threads", args.threads}};
  j["drift_removed"] = {{"vx", a.drift.vx}, {"vy", a.drift.vy}, {"local_flow_cells", a.flow_cells}};
  for (const stats::AxisAnalysis& r : a.axes) {
    const stats::ExponentFit& e = r.exponent;
    const stats::QGaussianFit& q = r.q_fit;
    nlohmann::json x;
    x["gamma"] = e.gamma;
    x["gamma_err"] = number(r.gamma_err);
    x["gamma_ci"] = {number(r.gamma_ci_low), number(r.gamma_ci_high)};
    x["error_method"] = r.error_method;
    x["gamma_err_sandwich"] = e.gamma_err;
    x["gamma_ci_sandwich"] = {e.ci_low, e.ci_high};
    x["gamma_naive_err"] = e.naive_gamma_err;
    x["gamma_lags"] = e.lags;
    x["gamma_tau_range"] = {e.tau_min, e.tau_max};
    x["gamma_tracks_used"] = e.tracks_used;
    x["prefactor"] = e.prefactor;
    x["q"] = q.q;
    x["q_err"] = number(r.q_err);
    x["q_err_observed_information"] = number(q.q_err);
    x["q_regular"] = r.q_regular;
    x["gamma_q_correlation"] = r.link.gamma_q_correlation;
    if (args.bootstrap > 0) {
      const stats::TrackBootstrap& b = r.bootstrap;
      x["track_bootstrap"] = {{"gamma_ci", {b.gamma_low, b.gamma_high}},
                              {"gamma_err", b.gamma_err},
                              {"gamma_valid", b.gamma_valid},
                              {"tail_index", number(b.tail_index)},
                              {"rate", b.rate},
                              {"gamma_subsample", b.gamma_subsample},
                              {"gamma_resamples", b.gamma_resamples},
                              {"q_err", b.q_err},
                              {"q_valid", b.q_valid},
                              {"q_subsample", b.q_subsample},
                              {"q_resamples", b.q_resamples},
                              {"q_failed", b.q_failed},
                              {"gamma_q_correlation", b.gamma_q_correlation},
                              {"message", b.message}};
    } else {
      x["track_bootstrap"] = nullptr;
    }
    x["location"] = q.location;
    x["scale"] = q.scale;
    x["q_fit_status"] = q.message;
    x["displacements"] = r.displacement_count;
    x["displacement_sd"] = r.displacement_sd;
    x["log_likelihood"] = q.log_likelihood;
    x["ks"] = {{"statistic", q.ks.statistic}, {"p_value", q.ks.p_value}};
    x["anderson_darling"] = {{"statistic", q.ad.statistic}, {"p_value", q.ad.p_value}};
    x["likelihood_ratio_vs_gaussian"] = {{"statistic", q.lr_statistic}, {"p_value", q.lr_p_value}};
    x["histogram_least_squares"] = {
        {"q", r.histogram_fit.q},         {"location", r.histogram_fit.location},
        {"scale", r.histogram_fit.scale}, {"chi2", r.histogram_fit.chi2},
        {"dof", r.histogram_fit.dof},     {"converged", r.histogram_fit.converged}};
    x["gamma_predicted"] = r.link.gamma_predicted;
    x["gamma_predicted_err"] = r.link.gamma_predicted_err;
    const bool undetermined = r.link.verdict == stats::LinkVerdict::kUndetermined;
    x["verdict"] = stats::link_verdict_name(r.link.verdict);
    x["z_score"] = undetermined ? nlohmann::json(nullptr) : number(r.link.z_score);
    x["consistent"] = undetermined ? nlohmann::json(nullptr) : nlohmann::json(r.link.consistent);
    if (undetermined) x["undetermined_reason"] = r.link.undetermined_reason;
    x["critical_z"] = r.link.critical_z;
    x["basis"] = r.link.basis;
    if (!r.link.note.empty()) x["note"] = r.link.note;
    if (r.crossover) {
      x["crossover"] = {{"gamma_short", r.crossover->gamma_short},
                        {"gamma_long", r.crossover->gamma_long},
                        {"tau_crossover", r.crossover->tau_crossover}};
    }
    std::vector<double> fitted_tau;
    for (long lag : e.lags) fitted_tau.push_back(static_cast<double>(lag) * a.frame_dt);
    x["fitted_msd"] = {
        {"lags", e.lags}, {"tau", fitted_tau}, {"msd", r.fitted_msd}, {"tracks", e.tracks_used}};
    x["msd"] = {{"kind", stats::msd_kind_name(r.msd.kind)},
                {"tau", r.msd.tau},
                {"msd", r.msd.msd},
                {"pairs", r.msd.pairs},
                {"mean_flow_displacement", r.mean_flow_displacement}};
    x["local_slope"] = {{"tau", r.slope.tau}, {"slope", r.slope.slope}};
    x["pdf_linear"] = histogram_json(r.linear_pdf);
    x["pdf_log"] = histogram_json(r.log_pdf);
    j["axes"][stats::axis_name(r.axis)] = x;
  }
  return j;
}

}  // namespace anomdiff::cli
