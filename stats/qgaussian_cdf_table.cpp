#include "stats/qgaussian_cdf_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace anomdiff::stats::detail {

namespace {

constexpr std::size_t kAnchorEvery = 64;
// A gap is integrated only if h |d log f/dx| <= kSmoothGap at both ends and h <= kSmoothGap rho
// (rho: the distance to the density's nearest singularity); else the tail is taken exactly.
constexpr double kSmoothGap = 0.25;
// Below this, 2-point Gauss-Legendre meets the same bound (see the header): most gaps of a large
// sample, at half the density evaluations.
constexpr double kTinyGap = 2.5e-3;

// 4-point Gauss-Legendre on [-1, 1] (Abramowitz & Stegun 25.4.30).
constexpr std::array<double, 4> kNodes = {-0.8611363115940526, -0.3399810435848563,
                                          0.3399810435848563, 0.8611363115940526};
constexpr std::array<double, 4> kWeights = {0.3478548451374538, 0.6521451548625461,
                                            0.6521451548625461, 0.3478548451374538};
constexpr double kTwoPointNode = 0.5773502691896258;  // 1/sqrt(3)

class Density {
 public:
  explicit Density(const nlde::QGaussian& g)
      : eps_(1.0 - g.q()),
        mu_(g.location()),
        inv_s_(1.0 / g.scale()),
        log_norm_(nlde::log_normalisation(g.q()) + std::log(g.scale())),
        reach_(eps_ > 0.0 ? g.scale() / std::sqrt(eps_) : g.scale() / std::sqrt(-eps_)) {}

  [[nodiscard]] double operator()(double x) const {
    const double u = (x - mu_) * inv_s_;
    const double a = eps_ * u * u;
    return a >= 1.0 ? 0.0 : std::exp(std::log1p(-a) / eps_ - log_norm_);
  }

  // The mass between a and b, by 4-point Gauss-Legendre.
  [[nodiscard]] double integral(double a, double b) const {
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    double sum = 0.0;
    for (std::size_t k = 0; k < kNodes.size(); ++k)
      sum += kWeights[k] * (*this)(mid + half * kNodes[k]);
    return half * sum;
  }

  // The same by 2-point Gauss-Legendre (nodes +-1/sqrt(3), weights 1), for tiny gaps.
  [[nodiscard]] double integral_tiny(double a, double b) const {
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    const double offset = half * kTwoPointNode;
    return half * ((*this)(mid - offset) + (*this)(mid + offset));
  }

  // The length over which the density is smooth at x: the inverse of |d log f/dx| =
  // 2|u|/(s (1 - a)), and at most the distance to the density's nearest singularity in the
  // complex plane (the support's edge for q < 1, x = mu +- i s/sqrt(q - 1) for q > 1).
  [[nodiscard]] double smooth_length(double x) const {
    const double d = std::abs(x - mu_);
    const double rho = eps_ > 0.0 ? reach_ - d : std::hypot(d, reach_);
    const double u = d * inv_s_;
    const double slope = 2.0 * u * inv_s_ / (1.0 - eps_ * u * u);
    return slope * rho > 1.0 ? 1.0 / slope : rho;
  }

 private:
  double eps_, mu_, inv_s_, log_norm_, reach_;
};

}  // namespace

CdfTable tabulate_cdf(const nlde::QGaussian& g, std::span<const double> sorted, WorkerPool& pool) {
  const std::size_t n = sorted.size();
  CdfTable t{std::vector<double>(n), std::vector<double>(n)};
  const double mu = g.location();
  // [0, below): x < mu, whose small tail is the lower one; [above, n): x > mu.
  const auto below =
      static_cast<std::size_t>(std::lower_bound(sorted.begin(), sorted.end(), mu) - sorted.begin());
  const auto above =
      static_cast<std::size_t>(std::upper_bound(sorted.begin(), sorted.end(), mu) - sorted.begin());
  const bool exact_only = g.q() == 1.0;  // no 1 - q to divide by; erf is cheap anyway
  const Density density(g);

  // Points at the location, and every point for q = 1: both tails exactly.
  auto both_exact = [&](std::size_t i) {
    t.lower[i] = nlde::cdf(g, sorted[i]);
    t.upper[i] = nlde::cdf_complement(g, sorted[i]);
  };
  for (std::size_t i = below; i < above; ++i) both_exact(i);

  // A block of the lower side runs outward-to-inward: its first point is the anchor and the
  // tail probability grows with i. The upper side is its mirror (anchor at the block's end).
  const std::size_t lower_blocks = (below + kAnchorEvery - 1) / kAnchorEvery;
  const std::size_t upper_blocks = (n - above + kAnchorEvery - 1) / kAnchorEvery;
  pool.run(lower_blocks + upper_blocks, [&](std::size_t b) {
    const bool lower = b < lower_blocks;
    const std::size_t first = lower ? b * kAnchorEvery : above + (b - lower_blocks) * kAnchorEvery;
    const std::size_t end = std::min(lower ? below : n, first + kAnchorEvery);
    if (exact_only) {
      for (std::size_t i = first; i < end; ++i) both_exact(i);
      return;
    }
    std::vector<double>& tail = lower ? t.lower : t.upper;
    std::vector<double>& other = lower ? t.upper : t.lower;
    auto exact_tail = [&](std::size_t i) {
      return lower ? nlde::cdf(g, sorted[i]) : nlde::cdf_complement(g, sorted[i]);
    };
    const std::size_t count = end - first;
    for (std::size_t j = 0; j < count; ++j) {
      // j-th point from the block's outer end.
      const std::size_t i = lower ? first + j : end - 1 - j;
      if (j == 0) {
        tail[i] = exact_tail(i);
      } else {
        const std::size_t prev = lower ? i - 1 : i + 1;
        const double lo = std::min(sorted[prev], sorted[i]), hi = std::max(sorted[prev], sorted[i]);
        const double length = std::min(density.smooth_length(lo), density.smooth_length(hi));
        const double gap = hi - lo;
        if (gap <= kTinyGap * length) {
          tail[i] = tail[prev] + density.integral_tiny(lo, hi);
        } else if (gap <= kSmoothGap * length) {
          tail[i] = tail[prev] + density.integral(lo, hi);
        } else {
          tail[i] = exact_tail(i);
        }
      }
      other[i] = 1.0 - tail[i];
    }
  });
  return t;
}

}  // namespace anomdiff::stats::detail
