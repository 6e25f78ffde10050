#include "dem/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dem/free_surface.hpp"
#include "dem/reinsertion.hpp"
#include "dem/time_step.hpp"

namespace anomdiff::dem {

namespace {
constexpr double kSettleCheckInterval = 0.1;  // [tau] between kinetic-energy checks
}  // namespace

SiloSimulation::SiloSimulation(const SiloConfig& config)
    : config_(config), rng_(config.protocol.seed) {
  validate(config_);
  const SiloParams& sp = config_.silo;
  const double min_d = 1.0 - sp.polydispersity;
  check_time_step(config_.contact, config_.integrator, sp.density * min_d * min_d);
  geometry_ = build_silo(sp, config_.protocol);
  system_.contact = config_.contact;
  system_.dt = config_.integrator.dt;
  system_.gravity = 1.0;
  system_.list = NeighborList(config_.integrator.skin);
  system_.walls = geometry_.walls;
  Particles& p = system_.particles;
  const double sigma = config_.protocol.initial_velocity_sigma;
  for (int k = 0; k < sp.grains; ++k) {
    const double d = 1.0 + sp.polydispersity * (2.0 * rng_.uniform() - 1.0);
    p.add(geometry_.lattice_x[k], geometry_.lattice_y_sites[k], 0.5 * d, sp.density, next_id_++);
    p.vx[k] = sigma * rng_.normal();
    p.vy[k] = sigma * rng_.normal();
  }
  settle_check_steps_ = std::max(1L, std::lround(kSettleCheckInterval / system_.dt));
  discharge_steps_total_ = std::lround(config_.protocol.discharge_time / system_.dt);
  system_.refresh_forces();
}

bool SiloSimulation::finished() const noexcept {
  return phase_ == Phase::kDischarge && discharge_steps() >= discharge_steps_total_;
}

void SiloSimulation::step(bool observed) {
  just_opened_ = false;
  system_.drift();
  if (phase_ == Phase::kDischarge) handle_exits();
  const long next = steps_ + 1;
  const bool settle_check =
      phase_ == Phase::kPreparation && !settled_ && next % settle_check_steps_ == 0;
  const bool last = phase_ == Phase::kDischarge && next - open_step_ >= discharge_steps_total_;
  // A settling check reads the grains' energy and heights after the kick; the landings read
  // the grains in flight and their neighbours there, which a fused kick records for them.
  system_.kick(!observed && !settle_check && !last, in_flight_);
  if (!in_flight_.empty()) follow_landings();
  ++steps_;
  if (settle_check) check_settled();
}

void SiloSimulation::check_settled() {
  const Particles& p = system_.particles;
  const bool all_in =
      std::all_of(p.y.begin(), p.y.end(), [&](double y) { return y < geometry_.hopper_y - 1.0; });
  const double ke = system_.kinetic_energy();
  const bool calm = ke < config_.protocol.settle_ke_per_grain * static_cast<double>(p.size());
  if (all_in && calm) {
    settled_ = true;
    settle_step_ = steps_;
    if (config_.protocol.open_outlet) end_preparation();
  } else if (time() >= config_.protocol.max_preparation_time && config_.protocol.open_outlet) {
    end_preparation();  // the cap: open anyway, settled_ stays false and is reported
  }
}

void SiloSimulation::end_preparation() {
  if (hold_) {
    ready_to_open_ = true;  // the caller saves the pile (or opens) before the next step
  } else {
    open_outlet();
  }
}

void SiloSimulation::open_outlet() {
  ready_to_open_ = false;
  ke_at_opening_ = system_.kinetic_energy();
  // The floor is the same for every orifice (dem/silo.hpp); cut the orifice out of it.
  const double half_d = 0.5 * config_.silo.orifice;
  const double kCut = 1e-9;  // [d] a floor grain whose edge is exactly at +-D/2 stays
  const WallGrains& old = system_.walls;
  WallGrains kept;
  for (std::size_t k = 0; k < old.size(); ++k) {
    const WallGroup g = old.group[k];
    if (g == WallGroup::kHopper || g == WallGroup::kPlug) continue;
    if (g == WallGroup::kBottom && std::abs(old.x[k]) - old.radius[k] < half_d - kCut) continue;
    kept.add(old.x[k], old.y[k], old.radius[k], g);
  }
  system_.walls = std::move(kept);
  system_.list.invalidate();
  system_.refresh_forces();  // the removed grains' forces are gone from the next kick on
  phase_ = Phase::kDischarge;
  open_step_ = steps_;
  just_opened_ = true;
}

void SiloSimulation::handle_exits() {
  const double exit_y = -config_.protocol.exit_depth;
  // The drift measured the lowest grain: most steps nobody is below the exit (NaN: unknown).
  if (system_.lowest_y() >= exit_y) return;
  Particles& p = system_.particles;
  const double t_now = (steps_ + 1 - open_step_) * system_.dt;  // the step being completed
  std::vector<int> contacts;  // the pile, found once per step at the first exit
  for (std::size_t i = 0; i < p.size();) {
    if (p.y[i] >= exit_y) {
      ++i;
      continue;
    }
    exit_times_.push_back(t_now);
    exit_ids_.push_back(p.id[i]);
    system_.grains_changed();  // removed or moved to the surface: the list is checked anew
    if (!config_.protocol.reinsert) {
      p.swap_remove(i);  // the grain now in slot i is examined next
      continue;
    }
    // Supports: grains of the pile, found before any insertion; grains in flight only when the
    // pile is covered (dem/reinsertion.hpp).
    if (contacts.empty()) {
      contacts = pile_grains(p, system_.walls, system_.list, in_flight_);
      for (const std::int32_t k : in_flight_) contacts[k] = kGrainInFlight;
    }
    contacts[i] = 0;  // the leaving grain supports nothing
    const std::optional<Placement> at = place_on_surface(
        i, config_.silo.width, config_.protocol.reinsert_gap, {p, contacts, system_.walls}, rng_);
    if (!at) {
      throw std::runtime_error("reinsertion at t = " + std::to_string(t_now) +
                               " tau: no free place on the free surface after " +
                               std::to_string(kMaxDraws) + " draws");
    }
    p.x[i] = at->x;
    p.y[i] = at->y;
    p.vx[i] = at->vx;
    p.vy[i] = at->vy;
    p.omega[i] = 0.0;
    p.id[i] = next_id_++;
    in_flight_.push_back(static_cast<std::int32_t>(i));
    in_flight_since_.push_back(steps_ + 1);
    contacts[i] = kGrainInFlight;
    ++i;
  }
}

// A reinserted grain has landed at its first overlap with any grain; its impact speed is the
// largest approach speed -v_n = -(v_i - v_j) . n over its contacts then.
void SiloSimulation::follow_landings() {
  const Particles& p = system_.particles;
  const WallGrains& w = system_.walls;
  std::size_t kept = 0;
  for (std::size_t m = 0; m < in_flight_.size(); ++m) {
    const std::int32_t i = in_flight_[m];
    // After the kick (recorded there when the kick ran the next drift too).
    const GrainMotion gi = system_.motion_after_kick(static_cast<std::size_t>(i));
    double approach = -1.0;  // < 0: no contact yet
    auto check = [&](double xj, double yj, double rj, double vxj, double vyj) {
      const double dx = gi.x - xj, dy = gi.y - yj, reach = p.radius[i] + rj;
      const double r2 = dx * dx + dy * dy;
      if (r2 >= reach * reach) return;
      const double dist = std::sqrt(r2);
      const double vn = ((gi.vx - vxj) * dx + (gi.vy - vyj) * dy) / dist;
      approach = std::max(approach, std::max(0.0, -vn));
    };
    for (int j : system_.list.mobile_neighbors(i)) {
      const GrainMotion gj = system_.motion_after_kick(static_cast<std::size_t>(j));
      check(gj.x, gj.y, p.radius[j], gj.vx, gj.vy);
    }
    for (int k : system_.list.wall_neighbors(i)) check(w.x[k], w.y[k], w.radius[k], 0.0, 0.0);
    if (approach >= 0.0) {
      max_landing_speed_ = std::max(max_landing_speed_, approach);
      max_flight_steps_ = std::max(max_flight_steps_, steps_ + 1 - in_flight_since_[m]);
    } else if (gi.y >= -config_.protocol.exit_depth) {
      in_flight_[kept] = i;  // still falling (a grain that left again is no longer followed)
      in_flight_since_[kept] = in_flight_since_[m];
      ++kept;
    }
  }
  in_flight_.resize(kept);
  in_flight_since_.resize(kept);
}

SiloSimulation::State SiloSimulation::state() const {
  if (system_.mid_step()) {
    throw std::logic_error("SiloSimulation::state: the grains are mid-step (step(false))");
  }
  State s;
  s.steps = steps_;
  s.open_step = open_step_;
  s.phase = static_cast<int>(phase_);
  s.settled = settled_;
  s.ke_at_opening = ke_at_opening_;
  s.max_landing_speed = max_landing_speed_;
  s.in_flight = in_flight_;
  s.in_flight_since = in_flight_since_;
  s.max_flight_steps = max_flight_steps_;
  s.next_id = next_id_;
  s.rng = rng_.state();
  s.particles = system_.particles;
  s.walls = system_.walls;
  s.exit_times = exit_times_;
  s.exit_ids = exit_ids_;
  return s;
}

void SiloSimulation::restore(const State& s) {
  if (system_.mid_step()) {
    throw std::logic_error("SiloSimulation::restore: the simulation is mid-step (step(false))");
  }
  steps_ = s.steps;
  open_step_ = s.open_step;
  phase_ = static_cast<Phase>(s.phase);
  settled_ = s.settled;
  ke_at_opening_ = s.ke_at_opening;
  max_landing_speed_ = s.max_landing_speed;
  in_flight_ = s.in_flight;
  in_flight_since_ = s.in_flight_since;
  max_flight_steps_ = s.max_flight_steps;
  next_id_ = s.next_id;
  rng_.set_state(s.rng);
  system_.particles = s.particles;  // forces and torques included: the next kick needs them
  system_.walls = s.walls;
  exit_times_ = s.exit_times;
  exit_ids_ = s.exit_ids;
  ready_to_open_ = false;
  system_.list.invalidate();
}

}  // namespace anomdiff::dem
