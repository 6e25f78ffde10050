#include "dem/reinsertion.hpp"

#include <algorithm>
#include <cmath>

namespace anomdiff::dem {

namespace {
// Centre height of a disk of radius r at horizontal offset dx when it rests on a disk of
// radius rs centred at height ys (|dx| < r + rs).
double on_top_of(double ys, double reach, double dx) {
  return ys + std::sqrt(reach * reach - dx * dx);
}
}  // namespace

std::optional<Landing> landing_height(
    double x, double r, std::size_t self, const Surroundings& around, bool in_flight_too) {
  const Particles& p = around.grains;
  const std::vector<int>& contacts = around.contacts;
  const WallGrains& w = around.walls;
  std::optional<Landing> best;
  auto consider = [&](double xs, double ys, double rs, long support) {
    const double reach = r + rs, dx = x - xs;
    if (std::abs(dx) >= reach) return;
    const double y = on_top_of(ys, reach, dx);
    if (!best || y > best->y) best = Landing{y, support};
  };
  for (std::size_t j = 0; j < p.size(); ++j) {
    const bool support =
        contacts[j] == kPileGrain || (in_flight_too && contacts[j] == kGrainInFlight);
    if (j != self && support) consider(p.x[j], p.y[j], p.radius[j], static_cast<long>(j));
  }
  for (std::size_t k = 0; k < w.size(); ++k) {
    if (w.group[k] == WallGroup::kBottom) {
      consider(w.x[k], w.y[k], w.radius[k], -1 - static_cast<long>(k));
    }
  }
  return best;
}

bool overlaps_any(
    double x, double y, double r, std::size_t self, const Particles& p, const WallGrains& w) {
  auto hits = [&](double xs, double ys, double rs) {
    const double dx = x - xs, dy = y - ys, reach = r + rs;
    return dx * dx + dy * dy < reach * reach;
  };
  for (std::size_t j = 0; j < p.size(); ++j) {
    if (j != self && hits(p.x[j], p.y[j], p.radius[j])) return true;
  }
  for (std::size_t k = 0; k < w.size(); ++k) {
    if (hits(w.x[k], w.y[k], w.radius[k])) return true;
  }
  return false;
}

std::optional<Placement> place_on_surface(std::size_t self,
                                          double width,
                                          double gap,
                                          const Surroundings& around,
                                          Random& rng,
                                          int max_tries) {
  const Particles& p = around.grains;
  const double r = p.radius[self], half_w = 0.5 * width;
  for (int attempt = 0; attempt < max_tries; ++attempt) {
    const double x = -half_w + r + rng.uniform() * (2.0 * (half_w - r));
    const bool in_flight_too = attempt >= kPileOnlyDraws;
    const std::optional<Landing> land = landing_height(x, r, self, around, in_flight_too);
    if (!land) continue;  // only over the orifice, with no grain above it: draw again
    const double y = land->y + gap;
    if (overlaps_any(x, y, r, self, p, around.walls)) continue;
    if (land->support < 0) return Placement{x, y, 0.0, 0.0};  // a floor grain: at rest
    const auto j = static_cast<std::size_t>(land->support);
    return Placement{x, y, p.vx[j], p.vy[j]};
  }
  return std::nullopt;
}

}  // namespace anomdiff::dem
