#include "dem/simulation.hpp"

#include <algorithm>
#include <cmath>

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

void SiloSimulation::step() {
  just_opened_ = false;
  system_.drift();
  if (phase_ == Phase::kDischarge) handle_exits();
  system_.kick();
  ++steps_;
  if (phase_ == Phase::kPreparation && !settled_ && steps_ % settle_check_steps_ == 0) {
    check_settled();
  }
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
  Particles& p = system_.particles;
  const double exit_y = -config_.protocol.exit_depth;
  const double half_w = 0.5 * config_.silo.width;
  const double t_now = (steps_ + 1 - open_step_) * system_.dt;  // the step being completed
  for (std::size_t i = 0; i < p.size();) {
    if (p.y[i] >= exit_y) {
      ++i;
      continue;
    }
    exit_times_.push_back(t_now);
    exit_ids_.push_back(p.id[i]);
    if (!config_.protocol.reinsert) {
      p.swap_remove(i);  // the grain now in slot i is examined next
      continue;
    }
    const double r = p.radius[i];
    const double top = *std::max_element(p.y.begin(), p.y.end());
    p.x[i] = -half_w + r + rng_.uniform() * (2.0 * (half_w - r));
    // Clear of every grain: centre distance >= r_i + r_j, both <= r_max = (1 + p)/2.
    p.y[i] = top + 1.0 + config_.silo.polydispersity + 0.01;
    p.vx[i] = p.vy[i] = p.omega[i] = 0.0;
    p.id[i] = next_id_++;
    ++i;
  }
}

SiloSimulation::State SiloSimulation::state() const {
  State s;
  s.steps = steps_;
  s.open_step = open_step_;
  s.phase = static_cast<int>(phase_);
  s.settled = settled_;
  s.ke_at_opening = ke_at_opening_;
  s.next_id = next_id_;
  s.rng = rng_.state();
  s.particles = system_.particles;
  s.walls = system_.walls;
  s.exit_times = exit_times_;
  s.exit_ids = exit_ids_;
  return s;
}

void SiloSimulation::restore(const State& s) {
  steps_ = s.steps;
  open_step_ = s.open_step;
  phase_ = static_cast<Phase>(s.phase);
  settled_ = s.settled;
  ke_at_opening_ = s.ke_at_opening;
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
