#include "dem/integrator.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "dem/drift_pass.hpp"
#include "dem/loop_team.hpp"

namespace anomdiff::dem {

DriftExtent half_kick_and_drift(Particles& p,
                                double dt,
                                double gravity,
                                std::span<const double> x0,
                                std::span<const double> y0) {
  const std::size_t n = p.size();
  const DriftArrays a = drift_arrays(p, x0, y0);
  const double h = 0.5 * dt;           // HalfKick's
  constexpr std::size_t kChunk = 256;  // grains per call of the vector pass
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<DriftExtent> extent(chunks);
  loop_team().for_each_range(chunks, [&](std::size_t first, std::size_t last, std::size_t) {
    for (std::size_t b = first; b < last; ++b) {
      const std::size_t begin = b * kChunk;
      extent[b] = drift_grains(a, begin, std::min(n, begin + kChunk), dt, h, gravity);
    }
  });
  DriftExtent all;  // max and min are exact in any order: nothing depends on the threads
  for (const DriftExtent& e : extent) all = both(all, e);
  if (!a.x0) all.max_displacement2 = std::numeric_limits<double>::infinity();
  return all;
}

void KickThenDrift::operator()(std::size_t begin,
                               std::size_t end,
                               std::size_t thread) const noexcept {
  const double h = 0.5 * dt_;  // HalfKick's
  half_kick_grains(a_, begin, end, h, gravity_);
  const auto from = std::lower_bound(watched_.begin(), watched_.end(), static_cast<int>(begin));
  for (auto at = from; at != watched_.end() && static_cast<std::size_t>(*at) < end; ++at) {
    const auto i = static_cast<std::size_t>(*at);
    after_kick_[at - watched_.begin()] = {a_.x[i], a_.y[i], a_.vx[i], a_.vy[i]};
  }
  DriftExtent& slot = extents_[thread * stride_];
  slot = both(slot, drift_grains(a_, begin, end, dt_, h, gravity_));
}

void half_kick(Particles& p, double dt, double gravity) {
  const std::size_t n = p.size();
  const HalfKick kick(p, dt, gravity);
  loop_team().for_each_range(n, [&](std::size_t begin, std::size_t end, std::size_t) {
    for (std::size_t i = begin; i < end; ++i) kick(i);
  });
}

}  // namespace anomdiff::dem
