// The seed paper's protocol on top of dem::System (no file I/O here; dem/run_silo.hpp writes):
//   1. filling: grains on a square lattice above a hopper get Gaussian random velocities
//      (sigma per component) and fall through the hopper into the flat silo;
//   2. settling: once every grain is below the hopper outlet, wait until the kinetic energy per
//      grain is below settle_ke_per_grain (checked every 0.1 tau), or until
//      max_preparation_time has passed (then settled() is false);
//   3. opening: the hopper, the lid and the floor grains of the orifice are removed; time since
//      opening starts. Steps 1-2 do not depend on the orifice (the closed floor is the same
//      for every orifice), so one prepared pile (dem/pile.hpp) serves every orifice;
//   4. discharge: a grain below y = -exit_depth has left; with reinsert it re-enters at rest on
//      the free surface of the pile (dem/reinsertion.hpp) with a new track id, else it is
//      removed. Each reinserted grain is followed until it lands: the largest relative normal
//      speed at a landing is the run's largest impact speed of reinserted grains.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "dem/params.hpp"
#include "dem/random.hpp"
#include "dem/silo.hpp"
#include "dem/system.hpp"

namespace anomdiff::dem {

enum class Phase : int { kPreparation = 0, kDischarge = 1 };

class SiloSimulation {
 public:
  // Validates the configuration and the time step, builds the silo and the initial lattice.
  explicit SiloSimulation(const SiloConfig& config);

  // One step. A caller that will not look at the grains before the next step (no output,
  // checkpoint or energy read after this one) says so with observed = false: the step may
  // then run the next step's drift in its force pass (System::kick(true), the same bits), and
  // mid_step() is true until the next step. The simulation fuses only where nothing of its
  // own looks either (a settling check, the last step; a reinserted grain's landing check
  // reads what the fused kick recorded for it and its neighbours).
  void step(bool observed = true);
  [[nodiscard]] bool mid_step() const noexcept { return system_.mid_step(); }

  [[nodiscard]] const SiloConfig& config() const noexcept { return config_; }
  [[nodiscard]] const System& system() const noexcept { return system_; }
  [[nodiscard]] const SiloGeometry& geometry() const noexcept { return geometry_; }
  [[nodiscard]] Phase phase() const noexcept { return phase_; }
  [[nodiscard]] long steps() const noexcept { return steps_; }
  [[nodiscard]] double time() const noexcept { return steps_ * system_.dt; }
  // Steps since the outlet opened (0 before).
  [[nodiscard]] long discharge_steps() const noexcept {
    return phase_ == Phase::kDischarge ? steps_ - open_step_ : 0;
  }
  [[nodiscard]] double discharge_time() const noexcept { return discharge_steps() * system_.dt; }
  [[nodiscard]] double open_time() const noexcept { return open_step_ * system_.dt; }
  [[nodiscard]] bool settled() const noexcept { return settled_; }
  // The step at which the settling criterion was met (valid when settled()).
  [[nodiscard]] long settle_step() const noexcept { return settle_step_; }
  [[nodiscard]] double ke_at_opening() const noexcept { return ke_at_opening_; }
  // Reinserted grains not landed yet, and the largest impact speed of those that did [d/tau].
  [[nodiscard]] std::size_t grains_in_flight() const noexcept { return in_flight_.size(); }
  [[nodiscard]] const std::vector<std::int32_t>& in_flight() const noexcept { return in_flight_; }
  [[nodiscard]] double max_landing_speed() const noexcept { return max_landing_speed_; }
  // The longest time from reinsertion to landing [tau].
  [[nodiscard]] double max_flight_time() const noexcept { return max_flight_steps_ * system_.dt; }
  // Time since opening of each exit, in order, and the track id of the grain that left.
  [[nodiscard]] const std::vector<double>& exit_times() const noexcept { return exit_times_; }
  [[nodiscard]] const std::vector<std::int64_t>& exit_ids() const noexcept { return exit_ids_; }
  // With hold set, the preparation stops where the outlet would open (settled, or at the cap):
  // ready_to_open() becomes true and step() must not be called until open_outlet().
  void hold_before_opening(bool hold) noexcept { hold_ = hold; }
  [[nodiscard]] bool ready_to_open() const noexcept { return ready_to_open_; }
  // Removes the hopper, the lid and the floor grains of the orifice (those whose extent reaches
  // into |x| < D/2); time since opening starts now. The same call whether the preparation just
  // ended in this run or was restored from a prepared pile: the two are bit-identical.
  void open_outlet();
  // True when the discharge phase has run for config().protocol.discharge_time.
  [[nodiscard]] bool finished() const noexcept;
  // True on the step on which the outlet opened (observers start there).
  [[nodiscard]] bool just_opened() const noexcept { return just_opened_; }

  // Exact state for checkpoints (dem/checkpoint.hpp); not mid_step() (std::logic_error).
  struct State {
    long steps = 0, open_step = 0;
    int phase = 0;
    bool settled = false;
    double ke_at_opening = 0.0, max_landing_speed = 0.0;
    std::vector<std::int32_t> in_flight;
    std::vector<std::int64_t> in_flight_since;
    std::int64_t max_flight_steps = 0;
    std::int64_t next_id = 0;
    std::array<std::uint64_t, 4> rng{};
    Particles particles;
    WallGrains walls;
    std::vector<double> exit_times;
    std::vector<std::int64_t> exit_ids;
  };
  [[nodiscard]] State state() const;
  void restore(const State& s);

 private:
  void check_settled();
  void end_preparation();
  void handle_exits();
  void follow_landings();

  SiloConfig config_;
  SiloGeometry geometry_;
  System system_;
  Random rng_;
  Phase phase_ = Phase::kPreparation;
  long steps_ = 0, open_step_ = 0, settle_step_ = 0;
  long settle_check_steps_ = 1, discharge_steps_total_ = 0;
  bool settled_ = false, just_opened_ = false, hold_ = false, ready_to_open_ = false;
  double ke_at_opening_ = 0.0, max_landing_speed_ = 0.0;
  std::vector<std::int32_t> in_flight_;        // slots of reinserted grains that have not landed
  std::vector<std::int64_t> in_flight_since_;  // the step each was reinserted on
  std::int64_t max_flight_steps_ = 0;
  std::int64_t next_id_ = 0;
  std::vector<double> exit_times_;
  std::vector<std::int64_t> exit_ids_;
};

}  // namespace anomdiff::dem
