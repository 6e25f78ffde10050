#include "dem/integrator.hpp"

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "dem/drift_pass.hpp"

namespace anomdiff::dem {

DriftExtent half_kick_and_drift(Particles& p,
                                double dt,
                                double gravity,
                                std::span<const double> x0,
                                std::span<const double> y0) {
  const std::size_t n = p.size();
  const bool measure = x0.size() == n && y0.size() == n;
  const DriftArrays a{p.x.data(),
                      p.y.data(),
                      p.vx.data(),
                      p.vy.data(),
                      p.omega.data(),
                      p.fx.data(),
                      p.fy.data(),
                      p.torque.data(),
                      p.inv_mass.data(),
                      p.inv_inertia.data(),
                      measure ? x0.data() : nullptr,
                      measure ? y0.data() : nullptr};
  const double h = 0.5 * dt;           // HalfKick's
  constexpr std::size_t kChunk = 256;  // grains per call of the vector pass
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<DriftExtent> extent(chunks);
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < chunks; ++b) {
    const std::size_t begin = b * kChunk;
    extent[b] = drift_grains(a, begin, std::min(n, begin + kChunk), dt, h, gravity);
  }
  DriftExtent all;  // max and min are exact in any order: nothing depends on the threads
  for (const DriftExtent& e : extent) all = both(all, e);
  if (!measure) all.max_displacement2 = std::numeric_limits<double>::infinity();
  return all;
}

void HalfKick::operator()(std::size_t begin, std::size_t end) const noexcept {
  const DriftArrays a{nullptr, nullptr, vx_,       vy_,          omega_,  fx_,
                      fy_,     torque_, inv_mass_, inv_inertia_, nullptr, nullptr};
  half_kick_grains(a, begin, end, h_, gravity_);
}

KickThenDrift::KickThenDrift(Particles& p,
                             double dt,
                             double gravity,
                             std::span<const double> x0,
                             std::span<const double> y0,
                             DriftExtent* extents,
                             std::size_t stride) noexcept
    : kick_(p, dt, gravity),
      x_(p.x.data()),
      y_(p.y.data()),
      vx_(p.vx.data()),
      vy_(p.vy.data()),
      omega_(p.omega.data()),
      fx_(p.fx.data()),
      fy_(p.fy.data()),
      torque_(p.torque.data()),
      inv_mass_(p.inv_mass.data()),
      inv_inertia_(p.inv_inertia.data()),
      x0_(x0.size() == p.size() && y0.size() == p.size() ? x0.data() : nullptr),
      y0_(x0_ ? y0.data() : nullptr),
      dt_(dt),
      gravity_(gravity),
      extents_(extents),
      stride_(stride) {}

void KickThenDrift::operator()(std::size_t begin, std::size_t end) const noexcept {
  kick_(begin, end);
  const auto from = std::lower_bound(watched_.begin(), watched_.end(), static_cast<int>(begin));
  for (auto at = from; at != watched_.end() && static_cast<std::size_t>(*at) < end; ++at) {
    const auto i = static_cast<std::size_t>(*at);
    after_kick_[at - watched_.begin()] = {x_[i], y_[i], vx_[i], vy_[i]};
  }
  const DriftArrays a{x_,  y_,      vx_,       vy_,          omega_, fx_,
                      fy_, torque_, inv_mass_, inv_inertia_, x0_,    y0_};
  DriftExtent& slot = extents_[static_cast<std::size_t>(omp_get_thread_num()) * stride_];
  slot = both(slot, drift_grains(a, begin, end, dt_, 0.5 * dt_, gravity_));
}

void half_kick(Particles& p, double dt, double gravity) {
  const std::size_t n = p.size();
  const HalfKick kick(p, dt, gravity);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) kick(i);
}

}  // namespace anomdiff::dem
