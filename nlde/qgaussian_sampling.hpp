// Exact sampling from the q-Gaussian family through its exact equivalences
// (nlde/qgaussian.hpp): Student-t for 1 < q < 3, symmetric Beta for q < 1, Gaussian at q = 1,
// each built from core/portable_random.hpp so that a seed gives the same numbers everywhere.
#pragma once

#include <cstddef>
#include <random>
#include <vector>

#include "nlde/qgaussian.hpp"

namespace anomdiff::nlde {

// One draw.
//   q = 1:      mu + s Z / sqrt(2)
//   1 < q < 3:  mu + s T / sqrt(3 - q), T = Z / sqrt(2 G(n/2) / n), n = (3-q)/(q-1)
//   q < 1:      mu + s (2 B - 1) / sqrt(1 - q), B = G1 / (G1 + G2), G1, G2 ~ Gamma(a), a =
//   (2-q)/(1-q)
[[nodiscard]] double sample(const QGaussian& g, std::mt19937_64& rng);

// `count` independent draws, in order.
[[nodiscard]] std::vector<double> sample(const QGaussian& g,
                                         std::mt19937_64& rng,
                                         std::size_t count);

}  // namespace anomdiff::nlde
