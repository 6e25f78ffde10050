#include "dem/run_silo.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "dem/atomic_file.hpp"
#include "dem/checkpoint.hpp"
#include "dem/config_json.hpp"
#include "dem/flow_intermittency.hpp"
#include "dem/memory_estimate.hpp"
#include "dem/pile.hpp"
#include "dem/silo_outputs.hpp"
#include "dem/simulation.hpp"
#include "dem/time_step.hpp"

namespace anomdiff::dem {

namespace {

volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int sig) { g_signal = sig; }

// Installs the SIGINT/SIGTERM handlers for the lifetime of a run, restores the old ones after.
class SignalGuard {
 public:
  SignalGuard() {
    g_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~SignalGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

using Clock = std::chrono::steady_clock;

constexpr double kFlowSkipFraction = kStationaryFraction;  // the start-up transient
// A pause: a gap between exits longer than this many mean gaps (1/rate). For a Poisson
// process P(gap > 10 mean gaps) = e^-10 = 4.5e-5, i.e. < 0.05 false pauses in 1000 exits.
constexpr double kPauseMultiple = 10.0;
// The paper's sampling: "a sampling time such that the mean displacement of the particles
// during it is of about 0.01 d".
constexpr double kTargetSampleDisplacement = 0.01;  // [d]
constexpr double kProgressInterval = 2.0;           // [s] of wall clock between progress lines

// The longest pause between consecutive exits (and after the last one), counted from the first
// exit so that the start-up (a grain needs ~2 tau to fall below the exit line) is not a pause.
double max_gap(const std::vector<double>& exits, double t_end) {
  if (exits.empty()) return t_end;
  double gap = 0.0;
  for (std::size_t k = 1; k < exits.size(); ++k) gap = std::max(gap, exits[k] - exits[k - 1]);
  return std::max(gap, t_end - exits.back());
}

void write_flow_csv(const std::filesystem::path& dir,
                    const std::vector<double>& exits,
                    double t_end,
                    double bin) {
  std::string out = "t_start,t_end,discharged,flow_rate\n";
  const long bins = std::max(1L, static_cast<long>(std::ceil(t_end / bin - 1e-9)));
  std::vector<long> counts(bins, 0);
  for (double t : exits) {
    const long b = std::min(bins - 1, static_cast<long>((t - 1e-12) / bin));
    ++counts[std::max(0L, b)];
  }
  char line[160];
  for (long b = 0; b < bins; ++b) {
    const double t0 = b * bin, t1 = std::min(t_end, (b + 1) * bin);
    std::snprintf(line, sizeof line, "%.10g,%.10g,%ld,%.10g\n", t0, t1, counts[b],
                  t1 > t0 ? counts[b] / (t1 - t0) : 0.0);
    out += line;
  }
  write_file_atomically(dir / "flow_rate.csv", out);
}

// Reads velocity_field.csv back and draws each time window (up to 8) as a heat map.
void write_png(const std::filesystem::path& dir, bool quiet) {
  std::ifstream in(dir / "velocity_field.csv");
  std::string line;
  std::getline(in, line);  // header
  std::ostringstream dat;
  long current = -1, windows = 0;
  std::vector<std::string> titles;
  while (std::getline(in, line)) {
    long w;
    double t0, t1, x, y, vy;
    long n;
    if (std::sscanf(line.c_str(), "%ld,%lf,%lf,%lf,%lf,%lf,%ld", &w, &t0, &t1, &x, &y, &vy, &n) !=
        7) {
      continue;
    }
    if (w >= 8) break;
    if (w != current) {
      if (current >= 0) dat << "\n\n";
      current = w;
      ++windows;
      char title[64];
      std::snprintf(title, sizeof title, "t = %.3g-%.3g", t0, t1);
      titles.emplace_back(title);
    }
    dat << x << ' ' << y << ' ' << vy << '\n';
  }
  if (windows == 0) return;
  write_file_atomically(dir / "velocity_field_plot.dat", dat.str());
  std::ostringstream gp;
  gp << "set terminal png size " << 320 * windows << ",640\n"
     << "set output 'velocity_field.png'\n"
     << "set multiplot layout 1," << windows << " title 'coarse-grained v_y [d/tau]'\n"
     << "set palette defined (0 'blue', 1 'white', 2 'red')\nset size ratio -1\n"
     << "set xlabel 'x [d]'\nset ylabel 'y [d]'\n";
  for (long w = 0; w < windows; ++w) {
    gp << "set title '" << titles[w] << "'\nplot 'velocity_field_plot.dat' index " << w
       << " using 1:2:3 with image notitle\n";
  }
  gp << "unset multiplot\n";
  write_file_atomically(dir / "velocity_field.gp", gp.str());
  const std::string cmd = "cd '" + dir.string() + "' && gnuplot velocity_field.gp 2>/dev/null";
  if (std::system(cmd.c_str()) != 0 && !quiet) {
    std::fprintf(stderr, "silo: warning: gnuplot failed; velocity_field.png not written\n");
  }
}

std::string describe_difference(const nlohmann::json& a, const nlohmann::json& b) {
  std::string diffs;
  for (auto it = a.begin(); it != a.end(); ++it) {
    if (!it->is_object()) continue;
    for (auto kt = it->begin(); kt != it->end(); ++kt) {
      const auto& other = b.contains(it.key()) ? b[it.key()] : nlohmann::json();
      if (!other.contains(kt.key()) || other[kt.key()] != kt.value()) {
        diffs += " " + it.key() + "." + kt.key() + " (run: " + kt.value().dump() +
                 ", given: " + (other.contains(kt.key()) ? other[kt.key()].dump() : "-") + ")";
      }
    }
  }
  return diffs;
}

// The settings that determine the results; the checkpoint interval does not (a resumed or
// checkpointed run is byte-identical to a plain one), so it stays in config.json only.
nlohmann::json summary_settings(const nlohmann::json& config_json) {
  nlohmann::json s = config_json;
  s["output"].erase("checkpoint_every");
  return s;
}

// The streams a resume continues must be what the checkpoint wrote (SiloOutputs::resume
// verifies length and checksum). The newest checkpoint whose streams match is used: a stream
// cut back after checkpoint.bin may still hold all that checkpoint.prev.bin wrote.
Checkpoint resume_outputs(const std::filesystem::path& dir,
                          const nlohmann::json& config_json,
                          const std::string& config_text,
                          SiloOutputs& outputs,
                          bool quiet) {
  std::vector<std::pair<std::string, Checkpoint>> found = read_checkpoints(dir);
  if (found.front().second.config_json != config_text) {
    nlohmann::json old;
    try {
      old = nlohmann::json::parse(found.front().second.config_json);
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument("--resume " + dir.string() + ": " + found.front().first +
                                  ": bad configuration: " + e.what());
    }
    throw std::invalid_argument("--resume " + dir.string() + ": settings differ from the run's:" +
                                describe_difference(old, config_json));
  }
  std::string first_reason;
  for (auto& [name, c] : found) {
    if (c.config_json != config_text) continue;
    try {
      outputs.resume(c.outputs);
    } catch (const std::invalid_argument& e) {
      if (first_reason.empty()) first_reason = e.what();
      continue;
    }
    if (!quiet && name != found.front().first) {
      std::fprintf(stderr, "silo: warning: %s; resumed from %s instead\n", first_reason.c_str(),
                   name.c_str());
    }
    return std::move(c);
  }
  throw std::invalid_argument(first_reason);
}

// What a fresh run writes before its first checkpoint: config.json and the .part streams.
void remove_unstarted_run(const std::filesystem::path& dir) {
  std::error_code ignored;
  std::filesystem::remove(dir / "config.json", ignored);
  std::filesystem::remove(dir / "checkpoint.bin.tmp", ignored);
  for (const auto& entry : std::filesystem::directory_iterator(dir, ignored)) {
    if (entry.path().extension() == ".part") std::filesystem::remove(entry.path(), ignored);
  }
}

}  // namespace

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

RunSiloResult run_silo(const SiloConfig& config, const RunSiloOptions& options) {
  validate(config);
  check_memory(config);  // before the simulation allocates anything
  const std::filesystem::path& dir = options.out_dir;
  const nlohmann::json config_json = to_json(config);
  const std::string config_text = config_json.dump(2) + "\n";
  const bool quiet = config.output.quiet;
  omp_set_num_threads(config.output.threads);

  SiloSimulation sim(config);  // validates and checks dt before anything is written
  SiloOutputs outputs(dir, config);
  Checkpoint ck;
  if (options.resume) {
    if (!std::filesystem::is_directory(dir)) {
      throw std::invalid_argument("--resume " + dir.string() + ": not a directory");
    }
    if (std::filesystem::exists(dir / "summary.json")) {  // finished: report, rewrite nothing
      std::ifstream sin(dir / "summary.json"), tin(dir / "timing.json");
      RunSiloResult done;
      done.completed = true;
      done.summary = nlohmann::json::parse(sin);
      if (tin) done.timing = nlohmann::json::parse(tin);
      if (done.summary.at("settings") != summary_settings(config_json)) {
        throw std::invalid_argument("--resume " + dir.string() +
                                    ": settings differ from the finished run's");
      }
      if (!quiet) std::fprintf(stderr, "silo: %s is already complete\n", dir.c_str());
      return done;
    }
    ck = resume_outputs(dir, config_json, config_text, outputs, quiet);
    sim.restore(ck.simulation);
    if (!quiet) {
      std::fprintf(stderr, "silo: resumed %s at t = %.4f tau\n", dir.c_str(), sim.time());
    }
  } else {
    if (std::filesystem::exists(dir / "config.json")) {
      throw std::invalid_argument("--out " + dir.string() +
                                  ": already holds a run (config.json); use --resume " +
                                  dir.string() + " or another directory");
    }
    Checkpoint pile;
    if (!options.from_pile.empty()) pile = read_pile(options.from_pile, config);  // or throws
    std::filesystem::create_directories(dir);
    // config.json claims the directory: created only if absent (link(2)), so of two runs
    // started into one --out at once exactly one goes on and the other is refused here, before
    // it writes anything (a check of exists() and a rename let both through, or broke one with
    // an I/O error on the shared temporary name).
    if (!create_file_exclusively(dir / "config.json", config_text)) {
      throw std::invalid_argument("--out " + dir.string() +
                                  ": already holds a run (config.json); use --resume " +
                                  dir.string() + " or another directory");
    }
    // Until its first checkpoint exists the directory holds no run that --resume could
    // continue: a failure before then (a full disk) removes what was written, so that --out
    // can use the directory again (issue 14, item 11).
    try {
      outputs.start();
      ck.config_json = config_text;
      if (options.from_pile.empty()) {
        outputs.observe(sim);  // t = 0 of the kinetic-energy series
      } else {
        // Exactly where a run that prepared the pile itself stands after its settling step,
        // before that step's observe(): its earlier energy rows, its state, the opening.
        outputs.append_energy_rows(pile.energy_rows);
        sim.restore(pile.simulation);
        sim.open_outlet();
        outputs.observe(sim);
        if (!quiet) {
          std::fprintf(stderr, "silo: opened the pile %s (prepared for %.2f tau)\n",
                       options.from_pile.c_str(), sim.open_time());
        }
      }
      ck.simulation = sim.state();
      ck.outputs = outputs.checkpoint_state();
      write_checkpoint(dir, ck);  // from here on the run is resumable
    } catch (...) {
      remove_unstarted_run(dir);
      throw;
    }
  }

  SignalGuard signals;
  const double dt = config.integrator.dt;
  const long ckpt_steps = config.output.checkpoint_every > 0
                              ? std::max(1L, std::lround(config.output.checkpoint_every / dt))
                              : 0;
  const auto start = Clock::now();
  auto last_progress = start;
  double wall_before = ck.wall_seconds;
  long disch_steps = ck.discharge_wall_steps;
  double disch_wall = ck.discharge_wall_seconds;
  auto save = [&]() {
    ck.simulation = sim.state();
    ck.outputs = outputs.checkpoint_state();
    ck.wall_seconds = wall_before + std::chrono::duration<double>(Clock::now() - start).count();
    ck.discharge_wall_steps = disch_steps;
    ck.discharge_wall_seconds = disch_wall;
    write_checkpoint(dir, ck);
  };

  const std::size_t grains = static_cast<std::size_t>(config.silo.grains);
  while (!sim.finished()) {
    const auto t_step = Clock::now();
    const bool discharging = sim.phase() == Phase::kDischarge;
    sim.step();
    outputs.observe(sim);
    if (discharging) {
      disch_wall += std::chrono::duration<double>(Clock::now() - t_step).count();
      ++disch_steps;
    }
    if (ckpt_steps && sim.steps() % ckpt_steps == 0) save();
    if (g_signal != 0) {
      save();
      if (!quiet) {
        std::fprintf(stderr,
                     "silo: signal %d at t = %.4f tau: checkpoint written; continue with "
                     "--resume %s\n",
                     static_cast<int>(g_signal), sim.time(), dir.c_str());
      }
      RunSiloResult r;
      r.completed = false;
      return r;
    }
    if (!quiet && sim.steps() % 1000 == 0) {
      const auto now = Clock::now();
      if (std::chrono::duration<double>(now - last_progress).count() >= kProgressInterval) {
        last_progress = now;
        const double rate =
            disch_wall > 0 ? disch_steps * static_cast<double>(grains) / disch_wall : 0.0;
        if (sim.phase() == Phase::kPreparation) {
          std::fprintf(
              stderr, "silo: preparing, t = %.2f tau, KE/N = %.3g m g d\n", sim.time(),
              sim.system().kinetic_energy() / static_cast<double>(sim.system().particles.size()));
        } else {
          const double left = config.protocol.discharge_time - sim.discharge_time();
          const double eta = disch_steps > 0 ? left / dt * disch_wall / disch_steps : 0.0;
          std::fprintf(
              stderr,
              "silo: discharge t = %.2f / %.2f tau, discharged %zu, %.3g particle-steps/s, "
              "ETA %.0f s\n",
              sim.discharge_time(), config.protocol.discharge_time, sim.exit_times().size(), rate,
              eta);
        }
      }
    }
  }

  save();  // the final state: resuming a finished run only rewrites the summary
  outputs.finish();
  const double T = sim.discharge_time();
  write_flow_csv(dir, sim.exit_times(), T, config.output.flow_bin);
  const FlowRate fr = flow_rate(sim.exit_times(), kFlowSkipFraction * T, T);
  const TimeStepReport ts = time_step_report(
      config.contact, config.integrator,
      config.silo.density * (1 - config.silo.polydispersity) * (1 - config.silo.polydispersity));

  RunSiloResult r;
  r.completed = true;
  nlohmann::json& s = r.summary;
  s["seed"] = config.protocol.seed;
  s["grains"] = config.silo.grains;
  s["orifice"] = config.silo.orifice;
  s["width"] = config.silo.width;
  s["simulated_time"] = T;
  s["preparation_time"] = sim.open_time();
  s["settled"] = sim.settled();
  s["ke_per_grain_at_opening"] = sim.ke_at_opening() / static_cast<double>(grains);
  s["discharged"] = sim.exit_times().size();
  // A rate from no exits is undefined, not zero (a clogged or too short run): null, and why.
  s["flow_rate_defined"] = fr.count > 0;
  s["flow_rate"] = fr.count > 0 ? nlohmann::json(fr.rate) : nlohmann::json();
  s["flow_rate_err"] = fr.count > 0 ? nlohmann::json(fr.error) : nlohmann::json();
  if (fr.count == 0) {
    s["flow_rate_note"] = "no grain left in the flow-rate window: the flow rate is undefined";
  }
  s["flow_rate_window"] = {kFlowSkipFraction * T, T};
  s["first_exit"] = sim.exit_times().empty() ? T : sim.exit_times().front();
  s["longest_gap_between_exits"] = max_gap(sim.exit_times(), T);
  {  // Intermittency over the flow-rate window (dem/flow_intermittency.hpp).
    const double t0 = kFlowSkipFraction * T;
    const auto& e = sim.exit_times();
    const long n = std::count_if(e.begin(), e.end(), [&](double t) { return t >= t0 && t < T; });
    const double pause = kPauseMultiple * (T - t0) / static_cast<double>(std::max(1L, n));
    if (T > t0) {
      const Intermittency im = flow_intermittency(e, t0, T, config.output.flow_bin, pause);
      s["intermittency"] = {{"window", {t0, T}},
                            {"exits", im.exits},
                            {"rate", im.rate},
                            {"mean_gap", im.mean_gap},
                            {"longest_gap", im.longest_gap},
                            {"bin", im.bin},
                            {"bins", im.bins},
                            {"fano_factor", im.fano_factor},
                            {"fano_factor_err", im.fano_factor_err},
                            {"pause_threshold", im.pause},
                            {"pause_multiple_of_mean_gap", kPauseMultiple},
                            {"pauses", im.pauses},
                            {"paused_fraction", im.paused_fraction}};
    }
  }
  {  // Where trajectories.csv's tracks start: the analysis needs the window to tell a grain
     // inside it from one followed beyond it.
    const SiloOutputs::State& o = outputs.state();
    s["trajectory_window"] = {{"x0", o.window_x0},
                              {"x1", o.window_x0 + config.output.window_width},
                              {"y0", o.window_y0},
                              {"y1", o.window_y0 + config.output.window_height},
                              {"follow_time", config.output.follow_time}};
  }
  {  // Mean displacement between consecutive samples of the window's grains.
    const SiloOutputs::State& o = outputs.state();
    const double sample_dt =
        std::max(1L, std::lround(config.output.sample_dt / dt)) * dt;  // as sampled
    nlohmann::json d;
    d["sample_dt"] = sample_dt;
    d["window"] = {kFlowSkipFraction * T, T};
    d["pairs_stationary"] = o.disp_pairs_stationary;
    d["pairs_all"] = o.disp_pairs_all;
    const double mean_st =
        o.disp_pairs_stationary > 0
            ? o.disp_sum_stationary / static_cast<double>(o.disp_pairs_stationary)
            : 0.0;
    d["mean_stationary"] = mean_st;
    d["mean_all"] =
        o.disp_pairs_all > 0 ? o.disp_sum_all / static_cast<double>(o.disp_pairs_all) : 0.0;
    d["target"] = kTargetSampleDisplacement;
    // |dr| grows linearly with the interval at these short times (ballistic): the interval
    // that would give the target displacement.
    d["sample_dt_for_target"] =
        mean_st > 0.0 ? sample_dt * kTargetSampleDisplacement / mean_st : 0.0;
    s["sample_displacement"] = d;
  }
  {  // Whole-run checks of the pile (dem/free_surface.hpp, docs/dem_output_format.md).
    const SurfaceExtremes& e = outputs.state().surface;
    const double f0 = e.fill_at_opening;
    const double change = std::max(std::abs(e.fill_min - f0), std::abs(e.fill_max - f0));
    nlohmann::json pj;
    pj["samples"] = e.samples;
    pj["packing_fraction_at_opening"] = e.packing_at_opening;
    pj["packing_fraction_min"] = e.packing_min;
    pj["area_balance_max_deviation"] = e.mass_balance_max_deviation;
    pj["fill_height_at_opening"] = f0;
    pj["fill_height_min"] = e.fill_min;
    pj["fill_height_max"] = e.fill_max;
    pj["fill_height_max_relative_change"] = f0 > 0 ? change / f0 : 0.0;
    pj["airborne_max"] = e.airborne_max;
    pj["airborne_max_fraction"] = e.airborne_max / static_cast<double>(grains);
    pj["airborne_max_t"] = e.airborne_max_t;
    pj["in_flight_max"] = e.in_flight_max;
    pj["largest_landing_speed"] = sim.max_landing_speed();
    pj["longest_flight_time"] = sim.max_flight_time();
    pj["largest_grain_speed_sampled"] = e.speed_max;
    pj["reference_impact_speed"] = config.integrator.reference_impact_speed;
    s["pile"] = pj;
  }
  s["contact_time"] = ts.contact_time;
  s["steps_per_contact"] = ts.steps_per_contact;
  s["settings"] = summary_settings(config_json);
  write_file_atomically(dir / "summary.json", s.dump(2) + "\n");

  nlohmann::json& t = r.timing;
  t["wall_seconds"] = wall_before + std::chrono::duration<double>(Clock::now() - start).count();
  t["discharge_wall_seconds"] = disch_wall;
  t["particle_steps_per_second"] =
      disch_wall > 0 ? disch_steps * static_cast<double>(grains) / disch_wall : 0.0;
  t["threads"] = config.output.threads;
  if (!options.from_pile.empty()) t["from_pile"] = options.from_pile.string();
  write_file_atomically(dir / "timing.json", t.dump(2) + "\n");
  if (config.output.png) write_png(dir, quiet);
  return r;
}

}  // namespace anomdiff::dem
