#include "validation/reference/random_packing.hpp"

#include <random>

namespace anomdiff::validation {

dem::Particles random_packing(
    int n, double box, double polydispersity, unsigned seed, double speed, double spin) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  dem::Particles p;
  for (int k = 0; k < n; ++k) {
    const double r = 0.5 * (1.0 + polydispersity * (2 * u(rng) - 1));
    p.add(box * u(rng), box * u(rng), r, 1.0, k);
    p.vx.back() = speed * (u(rng) - 0.5);
    p.vy.back() = speed * (u(rng) - 0.5);
    p.omega.back() = spin * (u(rng) - 0.5);
  }
  return p;
}

std::vector<std::pair<int, int>> brute_force_pairs(const dem::Particles& p, double extra) {
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
      const double cut = p.radius[i] + p.radius[j] + extra;
      if (dx * dx + dy * dy < cut * cut)
        pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  }
  return pairs;
}

}  // namespace anomdiff::validation
