// F and 1 - F of a q-Gaussian at many sorted points at once, for the goodness-of-fit tests.
//
// The exact tail probability (nlde::cdf, an incomplete beta function, ~1 us a point) is taken
// at every kAnchorEvery-th point of each side of the location and wherever a gap between
// neighbours is wide; between anchors the tail probability grows, away from the location, by
// the density integrated over each gap by 2- or 4-point Gauss-Legendre (exp/log1p at each node).
// Accuracy: 4-point Gauss-Legendre leaves 5.6e-10 h^9 f^(8) on a gap h (Abramowitz & Stegun
// 25.4.30). For f = exp(g), f^(8) ~ f g'^8 while g's higher derivatives are no larger than powers
// of g' (true for these densities away from a singularity, hence h <= rho/4), so the error is
// ~5.6e-10 (h g')^8 of the gap's mass: ~1e-14 at the h |g'| <= 1/4 required here. Gaps with
// h |g'| <= 2.5e-3 (and h <= 2.5e-3 rho), most of a large sample's, take 2-point Gauss-Legendre
// (two exp/log1p), whose 2.3e-4 h^5 f^(4) is ~2.3e-4 (h g')^4 of the gap's mass: the same
// ~1e-14 there. Wider gaps
// (the sparse far tails) get the exact value. Only sums of positive terms are formed, so small
// tail probabilities keep their relative accuracy; the tests check 1e-11 relative against
// nlde::cdf for eight members from q = -1 to 2.8.
#pragma once

#include <span>
#include <vector>

#include "nlde/qgaussian.hpp"
#include "stats/worker_pool.hpp"

namespace anomdiff::stats::detail {

struct CdfTable {
  std::vector<double> lower;  // P(X <= x_i)
  std::vector<double> upper;  // P(X > x_i)
};

// `sorted` ascending, each value inside the member's support. Same digits whatever the pool's
// thread count.
[[nodiscard]] CdfTable tabulate_cdf(const nlde::QGaussian& g,
                                    std::span<const double> sorted,
                                    WorkerPool& pool);

}  // namespace anomdiff::stats::detail
