// What a finished silo run says about itself (summary.json, docs/dem_output_format.md), as
// typed values: computed by summarize_silo, a pure function of the configuration, the final
// simulation state and the outputs' accumulators, so that the CLI, the campaign and the tests
// read fields, not JSON keys. The JSON form is dem/config_json.hpp's.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dem/flow_intermittency.hpp"
#include "dem/params.hpp"
#include "dem/silo_outputs.hpp"

namespace anomdiff::dem {

// Flow rate over [t0, t1] from the exit times, with a batch-means standard error over
// `blocks` equal sub-intervals.
struct FlowRate {
  double rate = 0.0, error = 0.0;
  long count = 0;
};
[[nodiscard]] FlowRate flow_rate(const std::vector<double>& exit_times,
                                 double t0,
                                 double t1,
                                 int blocks = 8);

// The start-up transient left out of the flow rate (dem/silo_outputs.hpp).
inline constexpr double kFlowSkipFraction = kStationaryFraction;
// A pause: a gap between exits longer than this many mean gaps (1/rate). For a Poisson
// process P(gap > 10 mean gaps) = e^-10 = 4.5e-5, i.e. < 0.05 false pauses in 1000 exits.
inline constexpr double kPauseMultiple = 10.0;
// The paper's sampling: "a sampling time such that the mean displacement of the particles
// during it is of about 0.01 d".
inline constexpr double kTargetSampleDisplacement = 0.01;  // [d]

struct FlowWindow {
  double t0 = 0.0, t1 = 0.0;  // [tau since opening]
};

// Where trajectories.csv's tracks start: the analysis needs the window to tell a grain inside
// it from one followed beyond it.
struct TrajectoryWindow {
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
  double follow_time = 0.0;
};

// Mean displacement between consecutive samples of the window's grains.
struct SampleDisplacement {
  double sample_dt = 0.0;  // as sampled (a whole number of steps)
  FlowWindow window;
  long pairs_stationary = 0, pairs_all = 0;
  double mean_stationary = 0.0, mean_all = 0.0;
  double target = kTargetSampleDisplacement;
  // |dr| grows linearly with the interval at these short times (ballistic): the interval that
  // would give the target displacement.
  double sample_dt_for_target = 0.0;
};

// Whole-run checks of the pile (dem/free_surface.hpp, docs/dem_output_format.md).
struct PileChecks {
  long samples = 0;
  double packing_fraction_at_opening = 0.0, packing_fraction_min = 0.0;
  double area_balance_max_deviation = 0.0;
  double fill_height_at_opening = 0.0, fill_height_min = 0.0, fill_height_max = 0.0;
  double fill_height_max_relative_change = 0.0;
  long airborne_max = 0;
  double airborne_max_fraction = 0.0, airborne_max_t = 0.0;
  long in_flight_max = 0;
  double largest_landing_speed = 0.0, longest_flight_time = 0.0;
  double largest_grain_speed_sampled = 0.0, reference_impact_speed = 0.0;
};

struct SiloSummary {
  std::uint64_t seed = 0;
  int grains = 0;
  double orifice = 0.0, width = 0.0;
  double simulated_time = 0.0;  // of discharge [tau]
  double preparation_time = 0.0;
  bool settled = false;
  double ke_per_grain_at_opening = 0.0;
  long discharged = 0;
  // Empty when no grain left in the window: a rate from no exits is undefined, not zero (a
  // clogged or too short run).
  std::optional<FlowRate> flow;
  FlowWindow flow_window;
  double first_exit = 0.0;
  double longest_gap_between_exits = 0.0;
  // Over flow_window (dem/flow_intermittency.hpp); empty for a run with no discharge time.
  std::optional<Intermittency> intermittency;
  TrajectoryWindow trajectory_window;
  SampleDisplacement sample_displacement;
  PileChecks pile;
  double contact_time = 0.0, steps_per_contact = 0.0;
  SiloConfig settings;  // the settings that determine the results
};

// Wall-clock figures of a run (timing.json), apart from the deterministic summary.
struct SiloTiming {
  double wall_seconds = 0.0;
  double discharge_wall_seconds = 0.0;
  double particle_steps_per_second = 0.0;
  int threads = 1;
  std::string from_pile;  // the pile the run started from; empty: it prepared its own
};

// What prepare_pile (dem/pile.hpp) reports.
struct PileSummary {
  double preparation_time = 0.0;
  bool settled = false;
  double ke_per_grain_at_opening = 0.0;
  int grains = 0;
  std::uint64_t seed = 0;
  double width = 0.0;
  long steps = 0;
  double wall_seconds = 0.0;
};

// The longest pause between consecutive exits (and after the last one), counted from the first
// exit so that the start-up (a grain needs ~2 tau to fall below the exit line) is not a pause.
[[nodiscard]] double longest_gap(const std::vector<double>& exits, double t_end);

[[nodiscard]] SiloSummary summarize_silo(const SiloConfig& config,
                                         const SiloSimulation& sim,
                                         const SiloOutputs::State& outputs);

}  // namespace anomdiff::dem
