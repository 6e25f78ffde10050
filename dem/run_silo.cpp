#include "dem/run_silo.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/stop_signals.hpp"
#include "dem/checkpoint.hpp"
#include "dem/config_json.hpp"
#include "dem/flow_intermittency.hpp"
#include "dem/memory_estimate.hpp"
#include "dem/run_start.hpp"
#include "dem/silo_outputs.hpp"
#include "dem/simulation.hpp"
#include "dem/velocity_field_plot.hpp"

namespace anomdiff::dem {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kProgressInterval = 2.0;  // [s] of wall clock between progress lines

void write_flow_csv(const std::filesystem::path& dir,
                    const std::vector<double>& exits,
                    double t_end,
                    double bin) {
  std::string out = "t_start,t_end,discharged,flow_rate\n";
  const FlowBins bins{t_end, bin};
  std::vector<long> counts(bins.count(), 0);
  for (double t : exits) ++counts[bins.bin_of(t)];
  char line[160];
  for (long b = 0; b < bins.count(); ++b) {
    const double t0 = bins.start(b), t1 = bins.end(b);
    std::snprintf(line, sizeof line, "%.10g,%.10g,%ld,%.10g\n", t0, t1, counts[b],
                  t1 > t0 ? counts[b] / (t1 - t0) : 0.0);
    out += line;
  }
  core::write_file_atomically(dir / "flow_rate.csv", out);
}

// Reads velocity_field.csv back and draws its first time windows (up to 8) as heat maps, through
// the shared runner (dem/velocity_field_plot.hpp). Not drawn, a warning names the reason and
// where the data and the script were kept; the run itself has succeeded.
void write_png(const std::filesystem::path& dir, bool quiet) {
  constexpr long kMaxPanels = 8;
  try {
    const std::vector<VelocityFieldRow> rows = read_velocity_field(dir / "velocity_field.csv");
    VelocityFieldPlot plot;
    plot.title = "coarse-grained v_y [d/tau]";
    for (const VelocityFieldRow& r : rows) {
      if (r.window < kMaxPanels && (plot.windows.empty() || plot.windows.back() != r.window)) {
        plot.windows.push_back(r.window);
      }
    }
    if (plot.windows.empty()) return;
    const core::GnuplotResult drawn = plot_velocity_field(dir, "velocity_field", rows, plot);
    if (!drawn.ok && !quiet) {
      std::fprintf(stderr, "silo: warning: velocity_field.png not written: %s\n",
                   drawn.error.c_str());
    }
  } catch (const std::exception& e) {
    if (!quiet) {
      std::fprintf(stderr, "silo: warning: velocity_field.png not written: %s\n", e.what());
    }
  }
}

// The step loop of a run: checkpoints every checkpoint_every and on SIGINT/SIGTERM, progress
// lines every kProgressInterval of wall clock, and the wall-clock figures of timing.json,
// carried across resumes by the checkpoint.
class StepLoop {
 public:
  StepLoop(const SiloConfig& config,
           const std::filesystem::path& dir,
           SiloSimulation& sim,
           SiloOutputs& outputs,
           Checkpoint& ck)
      : config_(config),
        dir_(dir),
        sim_(sim),
        outputs_(outputs),
        ck_(ck),
        start_(Clock::now()),
        last_progress_(start_),
        wall_before_(ck.wall_seconds),
        discharge_steps_(ck.discharge_wall_steps),
        discharge_wall_(ck.discharge_wall_seconds) {
    const double dt = config.integrator.dt;
    checkpoint_steps_ = config.output.checkpoint_every > 0
                            ? std::max(1L, std::lround(config.output.checkpoint_every / dt))
                            : 0;
  }

  // Steps to the end of the run (true, the final state saved) or to a signal (false, a
  // checkpoint written).
  bool run() {
    const core::StopSignals signals;
    while (!sim_.finished()) {
      // Nobody looks at the grains after this step: the simulation may run the next step's
      // drift in this one's force pass (SiloSimulation::step(false)).
      const long next = sim_.steps() + 1;
      const bool observed = outputs_.reads_grains_after(sim_, next) ||
                            (checkpoint_steps_ && next % checkpoint_steps_ == 0) ||
                            (!config_.output.quiet && next % 1000 == 0);  // report_progress
      step(observed);
      if (checkpoint_steps_ && sim_.steps() % checkpoint_steps_ == 0) save();
      if (core::stop_requested() != 0) {
        if (sim_.mid_step()) step(true);  // a checkpoint holds whole steps
        save();
        signal_ = core::stop_requested();
        return false;
      }
      if (!config_.output.quiet && sim_.steps() % 1000 == 0) report_progress();
    }
    save();  // the final state: resuming a finished run only rewrites the summary
    return true;
  }

  [[nodiscard]] int signal() const noexcept { return signal_; }

  void step(bool observed) {
    const auto t_step = Clock::now();
    const bool discharging = sim_.phase() == Phase::kDischarge;
    sim_.step(observed);
    outputs_.observe(sim_);
    if (discharging) {
      discharge_wall_ += std::chrono::duration<double>(Clock::now() - t_step).count();
      ++discharge_steps_;
    }
  }

  [[nodiscard]] SiloTiming timing() const {
    SiloTiming t;
    t.wall_seconds = wall_seconds();
    t.discharge_wall_seconds = discharge_wall_;
    t.particle_steps_per_second = particle_steps_per_second();
    t.threads = config_.output.threads;
    return t;
  }

 private:
  [[nodiscard]] double wall_seconds() const {
    return wall_before_ + std::chrono::duration<double>(Clock::now() - start_).count();
  }
  [[nodiscard]] double particle_steps_per_second() const {
    return discharge_wall_ > 0
               ? discharge_steps_ * static_cast<double>(config_.silo.grains) / discharge_wall_
               : 0.0;
  }

  void save() {
    ck_.simulation = sim_.state();
    ck_.outputs = outputs_.checkpoint_state();
    ck_.wall_seconds = wall_seconds();
    ck_.discharge_wall_steps = discharge_steps_;
    ck_.discharge_wall_seconds = discharge_wall_;
    write_checkpoint(dir_, ck_);
  }

  void report_progress() {
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_progress_).count() < kProgressInterval) return;
    last_progress_ = now;
    if (sim_.phase() == Phase::kPreparation) {
      std::fprintf(
          stderr, "silo: preparing, t = %.2f tau, KE/N = %.3g m g d\n", sim_.time(),
          sim_.system().kinetic_energy() / static_cast<double>(sim_.system().particles.size()));
      return;
    }
    const double left = config_.protocol.discharge_time - sim_.discharge_time();
    const double eta = discharge_steps_ > 0
                           ? left / config_.integrator.dt * discharge_wall_ / discharge_steps_
                           : 0.0;
    std::fprintf(stderr,
                 "silo: discharge t = %.2f / %.2f tau, discharged %zu, %.3g particle-steps/s, "
                 "ETA %.0f s\n",
                 sim_.discharge_time(), config_.protocol.discharge_time, sim_.exit_times().size(),
                 particle_steps_per_second(), eta);
  }

  const SiloConfig& config_;
  const std::filesystem::path& dir_;
  SiloSimulation& sim_;
  SiloOutputs& outputs_;
  Checkpoint& ck_;
  Clock::time_point start_, last_progress_;
  double wall_before_;
  long discharge_steps_;
  double discharge_wall_;
  long checkpoint_steps_ = 0;
  int signal_ = 0;
};

}  // namespace

void validate(const RunSiloOptions& options) {
  if (options.out_dir.empty()) {
    throw std::invalid_argument(
        "RunSiloOptions.out_dir is empty: a run writes its files into a directory of its own");
  }
}

RunSiloResult run_silo(const SiloConfig& config, const RunSiloOptions& options) {
  validate(options);
  validate(config);
  check_memory(config);  // before the simulation allocates anything
  const std::filesystem::path& dir = options.out_dir;
  const std::string config_text = config_json_text(config);
  omp_set_num_threads(config.output.threads);

  SiloSimulation sim(config);  // validates and checks dt before anything is written
  SiloOutputs outputs(dir, config);
  Checkpoint ck;
  if (options.resume) {
    if (std::optional<RunSiloResult> done = finished_run(dir, config)) return *std::move(done);
    ck = resume_run(dir, config_text, config, sim, outputs);
  } else {
    ck = start_fresh_run(dir, config_text, options.from_pile, config, sim, outputs);
  }
  StepLoop loop(config, dir, sim, outputs, ck);
  RunSiloResult r;
  r.completed = loop.run();
  if (!r.completed) {
    r.signal = loop.signal();
    r.stopped_at = sim.time();
    return r;
  }

  outputs.finish();
  write_flow_csv(dir, sim.exit_times(), sim.discharge_time(), config.output.flow_bin);
  r.summary = summarize_silo(config, sim, outputs.state());
  core::write_file_atomically(dir / "summary.json", summary_json_text(r.summary));
  r.timing = loop.timing();
  r.timing.from_pile = options.from_pile.string();
  core::write_file_atomically(dir / "timing.json", timing_json_text(r.timing));
  if (config.output.png) write_png(dir, config.output.quiet);
  return r;
}

}  // namespace anomdiff::dem
