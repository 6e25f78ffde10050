#include "dem/silo_summary.hpp"

#include <algorithm>
#include <cmath>

#include "dem/simulation.hpp"
#include "dem/time_step.hpp"

namespace anomdiff::dem {

FlowRate flow_rate(const std::vector<double>& exit_times, double t0, double t1, int blocks) {
  FlowRate f;
  if (!(t1 > t0) || blocks < 2) return f;
  std::vector<long> counts(blocks, 0);
  const double width = (t1 - t0) / blocks;
  for (double t : exit_times) {
    if (t <= t0 || t > t1) continue;
    ++f.count;
    ++counts[std::min(blocks - 1, static_cast<int>((t - t0) / width))];
  }
  f.rate = f.count / (t1 - t0);
  double ss = 0.0;
  for (long c : counts) ss += (c / width - f.rate) * (c / width - f.rate);
  f.error = std::sqrt(ss / (blocks - 1) / blocks);
  return f;
}

double longest_gap(const std::vector<double>& exits, double t_end) {
  if (exits.empty()) return t_end;
  double gap = 0.0;
  for (std::size_t k = 1; k < exits.size(); ++k) gap = std::max(gap, exits[k] - exits[k - 1]);
  return std::max(gap, t_end - exits.back());
}

namespace {

std::optional<Intermittency> intermittency_of(const std::vector<double>& e,
                                              FlowWindow w,
                                              double bin) {
  if (!(w.t1 > w.t0)) return std::nullopt;
  const long n = std::count_if(e.begin(), e.end(), [&](double t) { return t >= w.t0 && t < w.t1; });
  const double pause = kPauseMultiple * (w.t1 - w.t0) / static_cast<double>(std::max(1L, n));
  return flow_intermittency(e, w.t0, w.t1, bin, pause);
}

SampleDisplacement sample_displacement_of(const SiloConfig& config,
                                          const SiloOutputs::State& o,
                                          FlowWindow window) {
  const double dt = config.integrator.dt;
  SampleDisplacement d;
  d.sample_dt = std::max(1L, std::lround(config.output.sample_dt / dt)) * dt;  // as sampled
  d.window = window;
  d.pairs_stationary = o.disp_pairs_stationary;
  d.pairs_all = o.disp_pairs_all;
  d.mean_stationary = o.disp_pairs_stationary > 0
                          ? o.disp_sum_stationary / static_cast<double>(o.disp_pairs_stationary)
                          : 0.0;
  d.mean_all = o.disp_pairs_all > 0 ? o.disp_sum_all / static_cast<double>(o.disp_pairs_all) : 0.0;
  d.sample_dt_for_target =
      d.mean_stationary > 0.0 ? d.sample_dt * kTargetSampleDisplacement / d.mean_stationary : 0.0;
  return d;
}

PileChecks pile_checks_of(const SiloConfig& config,
                          const SiloSimulation& sim,
                          const SurfaceExtremes& e) {
  const double f0 = e.fill_at_opening;
  const double change = std::max(std::abs(e.fill_min - f0), std::abs(e.fill_max - f0));
  PileChecks p;
  p.samples = e.samples;
  p.packing_fraction_at_opening = e.packing_at_opening;
  p.packing_fraction_min = e.packing_min;
  p.area_balance_max_deviation = e.mass_balance_max_deviation;
  p.fill_height_at_opening = f0;
  p.fill_height_min = e.fill_min;
  p.fill_height_max = e.fill_max;
  p.fill_height_max_relative_change = f0 > 0 ? change / f0 : 0.0;
  p.airborne_max = e.airborne_max;
  p.airborne_max_fraction = e.airborne_max / static_cast<double>(config.silo.grains);
  p.airborne_max_t = e.airborne_max_t;
  p.in_flight_max = e.in_flight_max;
  p.largest_landing_speed = sim.max_landing_speed();
  p.longest_flight_time = sim.max_flight_time();
  p.largest_grain_speed_sampled = e.speed_max;
  p.reference_impact_speed = config.integrator.reference_impact_speed;
  return p;
}

}  // namespace

SiloSummary summarize_silo(const SiloConfig& config,
                           const SiloSimulation& sim,
                           const SiloOutputs::State& outputs) {
  const double T = sim.discharge_time();
  const std::vector<double>& exits = sim.exit_times();
  const double grains = static_cast<double>(config.silo.grains);
  SiloSummary s;
  s.seed = config.protocol.seed;
  s.grains = config.silo.grains;
  s.orifice = config.silo.orifice;
  s.width = config.silo.width;
  s.simulated_time = T;
  s.preparation_time = sim.open_time();
  s.settled = sim.settled();
  s.ke_per_grain_at_opening = sim.ke_at_opening() / grains;
  s.discharged = static_cast<long>(exits.size());
  s.flow_window = {kFlowSkipFraction * T, T};
  const FlowRate fr = flow_rate(exits, s.flow_window.t0, s.flow_window.t1);
  if (fr.count > 0) s.flow = fr;
  s.first_exit = exits.empty() ? T : exits.front();
  s.longest_gap_between_exits = longest_gap(exits, T);
  s.intermittency = intermittency_of(exits, s.flow_window, config.output.flow_bin);
  s.trajectory_window = {outputs.window_x0, outputs.window_x0 + config.output.window_width,
                         outputs.window_y0, outputs.window_y0 + config.output.window_height,
                         config.output.follow_time};
  s.sample_displacement = sample_displacement_of(config, outputs, s.flow_window);
  s.pile = pile_checks_of(config, sim, outputs.surface);
  const double polydispersity = config.silo.polydispersity;
  const TimeStepReport ts =
      time_step_report(config.contact, config.integrator,
                       config.silo.density * (1 - polydispersity) * (1 - polydispersity));
  s.contact_time = ts.contact_time;
  s.steps_per_contact = ts.steps_per_contact;
  s.settings = config;
  return s;
}

}  // namespace anomdiff::dem
