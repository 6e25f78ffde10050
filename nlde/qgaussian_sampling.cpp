#include "nlde/qgaussian_sampling.hpp"

#include <cmath>
#include <numbers>

#include "core/portable_random.hpp"
#include "nlde/q_maps.hpp"

namespace anomdiff::nlde {

double sample(const QGaussian& g, std::mt19937_64& rng) {
  const double q = g.q();
  double u;
  if (q == 1.0) {
    u = core::standard_normal(rng) * std::numbers::sqrt2 * 0.5;
  } else if (q > 1.0) {
    const double n = student_t_dof_from_q(q);
    const double z = core::standard_normal(rng);
    const double chi2_over_n = 2.0 * core::gamma_variate(0.5 * n, rng) / n;
    u = z / std::sqrt(chi2_over_n) / std::sqrt(3.0 - q);
  } else {
    const double a = beta_shape_from_q(q);
    const double g1 = core::gamma_variate(a, rng);
    const double g2 = core::gamma_variate(a, rng);
    u = ((g1 - g2) / (g1 + g2)) / std::sqrt(1.0 - q);  // 2B - 1 = (G1 - G2)/(G1 + G2)
  }
  return g.location() + g.scale() * u;
}

std::vector<double> sample(const QGaussian& g, std::mt19937_64& rng, std::size_t count) {
  std::vector<double> draws;
  draws.reserve(count);
  for (std::size_t i = 0; i < count; ++i) draws.push_back(sample(g, rng));
  return draws;
}

}  // namespace anomdiff::nlde
